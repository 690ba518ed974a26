// The C API: a thin layer over bgrid::PairFinder that catches everything and never throws.
#include <new>

#include "bgrid/bgrid.h"
#include "bgrid/pair_finder.hpp"

struct bgrid_finder {
  bgrid::PairFinder finder;
  // A failure detected by this layer (a NULL output pointer the C++ API has no slot for);
  // shown by bgrid_last_error instead of the finder's message while set.
  const char* api_error = nullptr;
};

namespace {

const char* const kNullFinder = "the finder is NULL";

int code(bgrid::Status s) {
  return static_cast<int>(s);
}

}  // namespace

extern "C" {

const char* bgrid_status_name(int status) {
  switch (status) {
    case BGRID_OK:
      return "ok";
    case BGRID_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case BGRID_ERROR_NONFINITE_COORDINATE:
      return "non-finite coordinate";
    case BGRID_ERROR_INVALID_SMOOTHING_LENGTH:
      return "invalid smoothing length";
    case BGRID_ERROR_CAPACITY_EXCEEDED:
      return "capacity exceeded";
    case BGRID_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case BGRID_ERROR_INTERNAL:
      return "internal error";
    default:
      return "unknown status";
  }
}

int bgrid_create(bgrid_finder** out) {
  if (out == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  *out = nullptr;
  try {
    *out = new bgrid_finder;
    return BGRID_OK;
  } catch (const std::bad_alloc&) {
    return BGRID_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    return BGRID_ERROR_INTERNAL;
  }
}

void bgrid_destroy(bgrid_finder* finder) {
  delete finder;
}

int bgrid_set_divisions(bgrid_finder* finder, int dim, const int* divisions) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  finder->api_error = nullptr;
  return code(finder->finder.set_divisions(dim, divisions));
}

int bgrid_set_pairs_only(bgrid_finder* finder, int on) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  finder->api_error = nullptr;
  finder->finder.set_pairs_only(on != 0);
  return BGRID_OK;
}

int bgrid_set_order(bgrid_finder* finder, int order) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  finder->api_error = nullptr;
  if (order != BGRID_ORDER_CANONICAL && order != BGRID_ORDER_ANY) {
    finder->api_error = order < 0 ? "order is negative: it must be 0 (canonical) or 1 (any)"
                                  : "order is neither 0 (canonical) nor 1 (any)";
    return BGRID_ERROR_INVALID_ARGUMENT;
  }
  finder->finder.set_order(order == BGRID_ORDER_ANY ? bgrid::PairFinder::Order::kAny
                                                    : bgrid::PairFinder::Order::kCanonical);
  return BGRID_OK;
}

int bgrid_set_threads(bgrid_finder* finder, int threads) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  finder->api_error = nullptr;
  return code(finder->finder.set_threads(threads));
}

int bgrid_find(bgrid_finder* finder, int dim, int n, const double* x, int nh, const double* h,
               int skf, int max_interaction, int* niac, int* pair_i, int* pair_j, double* w,
               double* dwdx, int* countiac) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  finder->api_error = nullptr;
  if (niac == nullptr) {
    finder->api_error = "niac is NULL";
    return BGRID_ERROR_INVALID_ARGUMENT;
  }
  bgrid::Particles particles;
  particles.dim = dim;
  particles.n = n;
  particles.x = x;
  particles.nh = nh;
  particles.h = h;
  bgrid::PairList out;
  out.capacity = max_interaction;
  out.pair_i = pair_i;
  out.pair_j = pair_j;
  out.w = w;
  out.dwdx = dwdx;
  out.countiac = countiac;
  const bgrid::Status s = finder->finder.find(particles, skf, out);
  if (s == bgrid::Status::kOk || s == bgrid::Status::kCapacityExceeded) *niac = out.niac;
  return code(s);
}

const char* bgrid_last_error(const bgrid_finder* finder) {
  if (finder == nullptr) return kNullFinder;
  if (finder->api_error != nullptr) return finder->api_error;
  return finder->finder.last_error();
}

int bgrid_divisions_used(const bgrid_finder* finder, int* divisions) {
  if (finder == nullptr || divisions == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  const std::array<int, 3> used = finder->finder.divisions_used();
  for (int d = 0; d < 3; ++d) divisions[d] = used[d];
  return BGRID_OK;
}

double bgrid_memory_bytes(const bgrid_finder* finder) {
  return finder == nullptr ? 0.0 : finder->finder.memory_bytes();
}

double bgrid_required_pairs(const bgrid_finder* finder) {
  return finder == nullptr ? 0.0 : static_cast<double>(finder->finder.required_pairs());
}

}  // extern "C"
