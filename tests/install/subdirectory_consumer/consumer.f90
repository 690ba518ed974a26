! A Fortran program of a project that adds bgrid as a subdirectory: module bgrid finds the pairs
! of a 1-D row with one h for all, checked against a search over all pairs (the legacy test,
! sqrt(dx**2) < 2h).
program subdirectory_consumer
  use, intrinsic :: iso_c_binding, only: c_double, c_int
  use bgrid
  implicit none
  integer, parameter :: n = 500, capacity = 4 * n
  real(c_double) :: x(1, n), h(1), w(capacity), dwdx(1, capacity)
  integer(c_int) :: niac, pair_i(capacity), pair_j(capacity), countiac(n)
  type(bgrid_finder) :: finder
  integer :: i, j, k, stat, expected
  character(len=200) :: message

  do i = 1, n
    x(1, i) = 0.01d0 * i + 0.003d0 * sin(1.3d0 * i)
  end do
  h(1) = 0.012d0
  expected = 0
  do i = 1, n
    do j = i + 1, n
      if (sqrt((x(1, i) - x(1, j))**2) < 2.0d0 * h(1)) expected = expected + 1
    end do
  end do

  message = ''
  call finder%find(x, h, 1, niac, pair_i, pair_j, countiac, w, dwdx, stat=stat, errmsg=message)
  if (stat /= BGRID_OK) then
    print '(a, a)', 'find failed: ', trim(message)
    error stop 1
  end if
  if (niac /= expected .or. sum(countiac) /= 2 * niac) then
    print '(a, i0, a, i0)', 'pairs: ', niac, ', search over all pairs: ', expected
    error stop 1
  end if
  do k = 1, niac
    if (.not. (sqrt((x(1, pair_i(k)) - x(1, pair_j(k)))**2) < 2.0d0 * h(1))) then
      print '(a, i0)', 'not a pair: ', k
      error stop 1
    end if
  end do
  print '(a, i0, a, i0, a)', 'Fortran consumer: ', niac, ' pairs of ', n, &
    ' particles, as the search over all pairs'
end program subdirectory_consumer
