// Runtime dispatch of the Liu kernel to its (dimension, kernel type) instantiation.
#include "bgrid/kernel.hpp"

namespace bgrid {
namespace {

template <int Dim, KernelType Kind>
void evaluate(double r, const double* dx, double h, double* w, double* dwdx) {
  using K = LiuKernel<Dim, Kind>;
  K::evaluate(r, dx, K::factors(h), *w, dwdx);
}

template <int Dim>
bool dispatch_kind(int skf, double r, const double* dx, double h, double* w, double* dwdx) {
  switch (skf) {
    case 1:
      evaluate<Dim, KernelType::kCubicSpline>(r, dx, h, w, dwdx);
      return true;
    case 2:
      evaluate<Dim, KernelType::kGaussian>(r, dx, h, w, dwdx);
      return true;
    case 3:
      evaluate<Dim, KernelType::kQuinticSpline>(r, dx, h, w, dwdx);
      return true;
    default:
      return false;
  }
}

}  // namespace

bool kernel(int dim, int skf, double r, const double* dx, double h, double* w, double* dwdx) {
  switch (dim) {
    case 1:
      return dispatch_kind<1>(skf, r, dx, h, w, dwdx);
    case 2:
      return dispatch_kind<2>(skf, r, dx, h, w, dwdx);
    case 3:
      return dispatch_kind<3>(skf, r, dx, h, w, dwdx);
    default:
      return false;
  }
}

}  // namespace bgrid
