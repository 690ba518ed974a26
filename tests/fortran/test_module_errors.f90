!> stat and errmsg of module bgrid: NaN and Inf coordinates, h <= 0, a bad kernel switch, bad
!> array shapes, and overflow of the pair arrays, which writes nothing past the capacity and
!> leaves the finder usable for a retry with larger arrays.
program test_module_errors
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan, ieee_positive_inf
  use bgrid, only: bgrid_finder, BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, &
                   BGRID_ERROR_NONFINITE_COORDINATE, BGRID_ERROR_INVALID_SMOOTHING_LENGTH, &
                   BGRID_ERROR_CAPACITY_EXCEEDED
  use pair_oracle, only: brute_force_pairs, lattice_points
  use bgrid_test_check, only: check, check_equal, check_finish
  implicit none
  integer, parameter :: m = 20, n = m*m, big = 20000
  type(bgrid_finder) :: finder
  double precision :: x(2, n), h(n), w(big), dwdx(2, big)
  integer :: pi(big), pj(big), c(n), niac, stat, niac_ref, needed
  integer :: pi_ref(big), pj_ref(big), c_ref(n)
  character(len=256) :: msg

  call lattice_points(2, m, 0.1d0, x)
  h = 0.1d0
  call brute_force_pairs(2, n, x, n, h, 1, niac_ref, pi_ref, pj_ref, c_ref)

  ! A NaN coordinate: the message names the particle and the coordinate.
  x(2, 17) = ieee_value(x(2, 17), ieee_quiet_nan)
  msg = ''
  call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_NONFINITE_COORDINATE, 'NaN coordinate: status')
  call check(index(msg, '17') > 0 .and. index(msg, 'x(2)') > 0, &
             'NaN coordinate: message names particle 17 and x(2): "'//trim(msg)//'"')
  x(2, 17) = ieee_value(x(2, 17), ieee_positive_inf)
  call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_NONFINITE_COORDINATE, 'Inf coordinate: status')
  call lattice_points(2, m, 0.1d0, x)

  ! h <= 0, per particle and uniform.
  h(5) = -1.0d0
  msg = ''
  call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_INVALID_SMOOTHING_LENGTH, 'negative h: status')
  call check(index(msg, '5') > 0, 'negative h: message names particle 5: "'//trim(msg)//'"')
  h = 0.0d0
  call finder%find(x, h(1:1), 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_INVALID_SMOOTHING_LENGTH, 'h = 0: status')
  h = 0.1d0

  ! A kernel switch outside 1..3, an h array of the wrong size, w without dwdx.
  call finder%find(x, h, 4, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_INVALID_ARGUMENT, 'skf = 4: status')
  call finder%find(x, h(1:7), 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_INVALID_ARGUMENT, 'size(h) = 7: status')
  call finder%find(x, h, 1, niac, pi, pj, c, w=w, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_INVALID_ARGUMENT, 'w without dwdx: status')

  ! Overflow: capacity 100 for more than 1000 pairs. Entries past the capacity keep their
  ! sentinel, niac reports the count needed, and a retry with that many entries succeeds.
  pi = -7
  pj = -7
  w = -7.0d0
  dwdx = -7.0d0
  msg = ''
  call finder%find_legacy(2, n, x, n, h, 1, 100, niac, pi, pj, w, dwdx, c, stat=stat, errmsg=msg)
  call check_equal(stat, BGRID_ERROR_CAPACITY_EXCEEDED, 'overflow: status')
  call check_equal(niac, niac_ref, 'overflow: niac is the required count')
  call check(len_trim(msg) > 0, 'overflow: a message')
  call check(all(pi(101:) == -7) .and. all(pj(101:) == -7) .and. all(w(101:) == -7.0d0) .and. &
             all(dwdx(:, 101:) == -7.0d0), 'overflow: nothing written past the capacity')
  needed = niac
  call finder%find_legacy(2, n, x, n, h, 1, needed, niac, pi, pj, w, dwdx, c, stat=stat)
  call check_equal(stat, BGRID_OK, 'retry with the required capacity: status')
  call check(niac == niac_ref .and. all(pi(1:niac) == pi_ref(1:niac)) .and. &
             all(pj(1:niac) == pj_ref(1:niac)) .and. all(c == c_ref), 'retry: the full pair list')
  call check(finder%last_error() == '', 'retry: last error cleared')

  ! Assumed-shape arrays that are too small overflow the same way.
  call finder%find(x, h, 1, niac, pi(1:50), pj(1:50), c, w=w(1:50), dwdx=dwdx(:, 1:50), &
                   stat=stat)
  call check(stat == BGRID_ERROR_CAPACITY_EXCEEDED .and. niac == niac_ref, &
             'assumed-shape overflow: status and required count')

  ! N = 0 and N = 1 are valid and give no pairs.
  call finder%find(x(:, 1:0), h(1:1), 1, niac, pi, pj, c, stat=stat)
  call check(stat == BGRID_OK .and. niac == 0, 'N = 0: no pairs')
  call finder%find(x(:, 1:1), h(1:1), 1, niac, pi, pj, c, stat=stat)
  call check(stat == BGRID_OK .and. niac == 0 .and. c(1) == 0, 'N = 1: no pairs')

  call check_finish()
end program test_module_errors
