!> The legacy kernel(r, dx, hsml, w, dwdx), compiled with this test's param.inc, made callable
!> from C++ under a fixed name.
subroutine legacy_kernel(r, dx, hsml, w, dwdx) bind(C, name='legacy_kernel')
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  real(c_double), intent(in) :: r, hsml
  real(c_double), intent(in) :: dx(*)
  real(c_double), intent(out) :: w
  real(c_double), intent(out) :: dwdx(*)
  external :: kernel
  call kernel(r, dx, hsml, w, dwdx)
end subroutine legacy_kernel
