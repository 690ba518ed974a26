!> Creating, using and destroying finders many times: explicit destroy, re-create, and
!> finalisation at the end of a block. Run under valgrind, it must leak nothing.
program test_module_lifecycle
  use bgrid, only: bgrid_finder, BGRID_OK
  use pair_oracle, only: lattice_points
  use bgrid_test_check, only: check, check_equal, check_finish
  implicit none
  integer, parameter :: m = 12, n = m*m, cap = 5000, rounds = 300
  double precision :: x(2, n), h(1), w(cap), dwdx(2, cap)
  integer :: pi(cap), pj(cap), c(n), niac, first, k, stat, failures
  type(bgrid_finder) :: kept

  call lattice_points(2, m, 0.1d0, x)
  h = 0.1d0
  call kept%find(x, h, 1, first, pi, pj, c, w=w, dwdx=dwdx)
  call check(first > 0, 'a first find')

  failures = 0
  do k = 1, rounds
    call kept%destroy()
    if (kept%is_created()) failures = failures + 1
    call kept%create(stat=stat)
    if (stat /= BGRID_OK .or. .not. kept%is_created()) failures = failures + 1
    call kept%create()  ! re-creating a created finder frees the old one
    call kept%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx)
    if (niac /= first) failures = failures + 1
    block
      type(bgrid_finder) :: scoped
      call scoped%set_divisions([mod(k, 9) + 1, 2])
      call scoped%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx)
      if (niac /= first) failures = failures + 1
    end block
  end do
  call check_equal(failures, 0, 'rounds with a wrong state or result')
  call kept%destroy()
  call kept%destroy()  ! destroying twice is harmless
  call check(.not. kept%is_created(), 'destroyed at the end')
  call check_finish()
end program test_module_lifecycle
