!> Without stat, a bad order is an error stop with the module's message. CTest expects the
!> message; the line after the call must never be reached.
program test_module_order_error_stop
  use bgrid, only: bgrid_finder
  implicit none
  type(bgrid_finder) :: finder
  double precision :: x(1, 5), h(5), w(10), dwdx(1, 10)
  integer :: pi(10), pj(10), c(5), niac

  x(1, :) = [0.0d0, 0.1d0, 0.2d0, 0.3d0, 0.4d0]
  h = 0.1d0
  call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, order=7)
  print '(a)', 'NOT STOPPED'
end program test_module_order_error_stop
