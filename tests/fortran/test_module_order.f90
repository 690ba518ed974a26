!> The optional argument order of module bgrid. With order = BGRID_ORDER_ANY both find forms
!> give the pair set of the canonical run (and of the brute force), each pair once with
!> pair_i < pair_j, each pair's w and dwdx with the same bits as in the canonical run, and the
!> same countiac, in 1, 2 and 3 dimensions, every kernel, uniform and per-particle h, one and two
!> threads, also in pairs-only mode and above the size where the library's search runs in
!> parallel. The order itself is not checked: the library may choose any. A bad order gives
!> BGRID_ERROR_INVALID_ARGUMENT through stat and errmsg and writes nothing.
program test_module_order
  use bgrid, only: bgrid_finder, BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, &
                   BGRID_ERROR_CAPACITY_EXCEEDED, BGRID_ORDER_CANONICAL, BGRID_ORDER_ANY
  use pair_oracle, only: brute_force_pairs, random_points
  use bgrid_test_check, only: check, check_equal, check_finish
  implicit none
  type(bgrid_finder) :: finder
  integer :: ndim, skf, nh, n, threads
  character(len=80) :: label
  double precision, allocatable :: x(:, :), h(:)
  ! The canonical list (_c) and the any-order list (_a) of the case being compared.
  integer :: niac_c, niac_a
  integer, allocatable :: pi_c(:), pj_c(:), c_c(:), pi_a(:), pj_a(:), c_a(:)
  double precision, allocatable :: w_c(:), dwdx_c(:, :), w_a(:), dwdx_a(:, :)

  call check(BGRID_ORDER_CANONICAL /= BGRID_ORDER_ANY, 'the two orders are distinct constants')

  do threads = 1, 2
    call finder%set_threads(threads)
    do ndim = 1, 3
      do skf = 1, 3
        do nh = 0, 1
          n = 500
          allocate (x(ndim, n), h(n))
          call random_points(ndim, n, 1.0d0, 7*ndim + skf, x)
          call random_points(1, n, 1.0d0, 3, h)
          h = (0.5d0 + h)*(4.0d0/n)**(1.0d0/ndim)
          if (nh == 1) h = h(1)
          write (label, '(a,i0,a,i0,a,a,a,i0)') 'dim=', ndim, ' skf=', skf, ' h=', &
            merge('uniform     ', 'per particle', nh == 1), ' threads=', threads
          call compare(x, h(1:merge(1, n, nh == 1)), skf, .true., trim(label))
          deallocate (x, h)
        end do
      end do
    end do
    ! Above the library's threshold for the parallel search (20,000 particles), against the
    ! canonical run only (the brute force would take too long here).
    n = 40000
    allocate (x(2, n), h(1))
    call random_points(2, n, 1.0d0, 77, x)
    h = 0.6d0/sqrt(dble(n))
    write (label, '(a,i0,a,i0)') 'dim=2 n=', n, ' threads=', threads
    call compare(x, h, 1, .false., trim(label))
    deallocate (x, h)
  end do

  call check_bad_order()
  ! The lists of the last case: check_finish ends the program with a stop, after which the leak
  ! checker of the sanitized build counts what is still allocated.
  if (allocated(pi_c)) deallocate (pi_c, pj_c, c_c, pi_a, pj_a, c_a, w_c, dwdx_c, w_a, dwdx_a)
  call check_finish()

contains

  ! Any order against canonical (both find forms, and pairs-only), and canonical against the
  ! brute force when with_oracle.
  subroutine compare(x, h, skf, with_oracle, label)
    double precision, intent(in) :: x(:, :), h(:)
    integer, intent(in) :: skf
    logical, intent(in) :: with_oracle
    character(len=*), intent(in) :: label
    integer :: n, ndim, cap, niac_ref, stat
    integer, allocatable :: pi_ref(:), pj_ref(:), c_ref(:)
    character(len=200) :: msg

    ndim = size(x, 1)
    n = size(x, 2)
    if (allocated(pi_c)) deallocate (pi_c, pj_c, c_c, pi_a, pj_a, c_a, w_c, dwdx_c, w_a, dwdx_a)
    allocate (c_c(n), c_a(n))
    ! The capacity from a first pairs-only call that overflows on purpose.
    allocate (pi_c(1), pj_c(1))
    call finder%find(x, h, skf, niac_c, pi_c(1:0), pj_c(1:0), c_c, stat=stat, &
                     order=BGRID_ORDER_ANY)
    call check(stat == BGRID_ERROR_CAPACITY_EXCEEDED .or. (stat == BGRID_OK .and. niac_c == 0), &
               label//': capacity probe')
    cap = max(niac_c, 1)
    deallocate (pi_c, pj_c)
    allocate (pi_c(cap), pj_c(cap), pi_a(cap), pj_a(cap), w_c(cap), w_a(cap))
    allocate (dwdx_c(ndim, cap), dwdx_a(ndim, cap))

    msg = ''
    call finder%find(x, h, skf, niac_c, pi_c, pj_c, c_c, w=w_c, dwdx=dwdx_c, stat=stat, &
                     errmsg=msg)
    call check_equal(stat, BGRID_OK, label//': canonical find '//trim(msg))
    if (with_oracle) then
      allocate (pi_ref(cap), pj_ref(cap), c_ref(n))
      call brute_force_pairs(ndim, n, x, size(h), h, skf, niac_ref, pi_ref, pj_ref, c_ref)
      call check(niac_ref > n, label//': the oracle finds pairs')
      call check(niac_c == niac_ref .and. all(pi_c(1:niac_c) == pi_ref(1:niac_c)) .and. &
                 all(pj_c(1:niac_c) == pj_ref(1:niac_c)) .and. all(c_c == c_ref), &
                 label//': canonical = the brute force, in its order')
    end if

    ! find, with w and dwdx.
    pi_a = -7
    pj_a = -7
    c_a = -7
    call finder%find(x, h, skf, niac_a, pi_a, pj_a, c_a, w=w_a, dwdx=dwdx_a, stat=stat, &
                     errmsg=msg, order=BGRID_ORDER_ANY)
    call check_equal(stat, BGRID_OK, label//': any-order find '//trim(msg))
    call check_same_set(label//': find, any order', .true.)

    ! find_legacy.
    pi_a = -7
    pj_a = -7
    c_a = -7
    call finder%find_legacy(ndim, n, x, size(h), h, skf, cap, niac_a, pi_a, pj_a, w_a, dwdx_a, &
                            c_a, stat=stat, order=BGRID_ORDER_ANY)
    call check_equal(stat, BGRID_OK, label//': any-order find_legacy')
    call check_same_set(label//': find_legacy, any order', .true.)

    ! Pairs-only mode: w and dwdx are not passed.
    pi_a = -7
    pj_a = -7
    c_a = -7
    call finder%find(x, h, skf, niac_a, pi_a, pj_a, c_a, stat=stat, order=BGRID_ORDER_ANY)
    call check_equal(stat, BGRID_OK, label//': any-order pairs-only find')
    call check_same_set(label//': pairs only, any order', .false.)

    ! An explicit canonical order after the any-order calls is the canonical list again.
    call finder%find(x, h, skf, niac_a, pi_a, pj_a, c_a, w=w_a, dwdx=dwdx_a, stat=stat, &
                     order=BGRID_ORDER_CANONICAL)
    call check(stat == BGRID_OK .and. niac_a == niac_c .and. &
               all(pi_a(1:niac_a) == pi_c(1:niac_c)) .and. &
               all(pj_a(1:niac_a) == pj_c(1:niac_c)) .and. &
               all(transfer(w_a(1:niac_a), [0_8]) == transfer(w_c(1:niac_c), [0_8])), &
               label//': order = BGRID_ORDER_CANONICAL after any order: the canonical list')
  end subroutine compare

  ! The any-order list (pi_a, ...) holds the canonical list's pairs, each once, with
  ! pair_i < pair_j, the same countiac and, when with_kernel, the same bits of w and dwdx.
  ! The canonical list is sorted by pair_i then pair_j, so each pair is found by bisection.
  subroutine check_same_set(label, with_kernel)
    character(len=*), intent(in) :: label
    logical, intent(in) :: with_kernel
    logical, allocatable :: seen(:)
    integer :: k, pos, bad_order, missing, twice, bad_bits

    call check_equal(niac_a, niac_c, label//': pair count')
    call check(all(c_a == c_c), label//': countiac')
    if (niac_a /= niac_c) return
    allocate (seen(niac_c))
    seen = .false.
    bad_order = 0
    missing = 0
    twice = 0
    bad_bits = 0
    do k = 1, niac_a
      if (pi_a(k) >= pj_a(k)) bad_order = bad_order + 1
      pos = locate(pi_a(k), pj_a(k))
      if (pos == 0) then
        missing = missing + 1
        cycle
      end if
      if (seen(pos)) twice = twice + 1
      seen(pos) = .true.
      if (with_kernel) then
        if (transfer(w_a(k), 0_8) /= transfer(w_c(pos), 0_8) .or. &
            any(transfer(dwdx_a(:, k), [0_8]) /= transfer(dwdx_c(:, pos), [0_8]))) &
          bad_bits = bad_bits + 1
      end if
    end do
    call check_equal(bad_order, 0, label//': pairs with pair_i >= pair_j')
    call check_equal(missing, 0, label//': pairs not in the canonical list')
    call check_equal(twice, 0, label//': pairs written twice')
    call check(all(seen), label//': every canonical pair is there')
    if (with_kernel) call check_equal(bad_bits, 0, label//': pairs whose w or dwdx bits differ')
  end subroutine check_same_set

  ! The position of pair (i, j) in the canonical list, 0 if it is not there.
  integer function locate(i, j)
    integer, intent(in) :: i, j
    integer :: lo, hi, mid

    lo = 1
    hi = niac_c
    locate = 0
    do while (lo <= hi)
      mid = (lo + hi)/2
      if (pi_c(mid) == i .and. pj_c(mid) == j) then
        locate = mid
        return
      else if (pi_c(mid) < i .or. (pi_c(mid) == i .and. pj_c(mid) < j)) then
        lo = mid + 1
      else
        hi = mid - 1
      end if
    end do
  end function locate

  ! A bad order: BGRID_ERROR_INVALID_ARGUMENT with a message naming the value, from both find
  ! forms, with and without w and dwdx; nothing is written; the finder works afterwards.
  subroutine check_bad_order()
    integer, parameter :: n = 50, cap = 2000
    double precision :: x(2, n), h(1), w(cap), dwdx(2, cap)
    integer :: pi(cap), pj(cap), c(n), niac, stat, k, bad(3)
    character(len=200) :: msg
    character(len=16) :: value

    call random_points(2, n, 1.0d0, 5, x)
    h = 0.1d0
    bad = [2, -1, 12345]
    do k = 1, size(bad)
      write (value, '(i0)') bad(k)
      pi = -7
      pj = -7
      c = -7
      w = -7.0d0
      dwdx = -7.0d0
      niac = -7
      msg = ''
      call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg, &
                       order=bad(k))
      call check_equal(stat, BGRID_ERROR_INVALID_ARGUMENT, 'find, order = '//trim(value))
      call check(index(msg, 'order = '//trim(value)) > 0 .and. &
                 index(msg, 'BGRID_ORDER_CANONICAL') > 0 .and. index(msg, 'BGRID_ORDER_ANY') > 0, &
                 'find, order = '//trim(value)//': the message names the value and the '// &
                 'orders: "'//trim(msg)//'"')
      call check(niac == 0 .and. all(pi == -7) .and. all(pj == -7) .and. all(c == -7) .and. &
                 all(w == -7.0d0) .and. all(dwdx == -7.0d0), &
                 'find, order = '//trim(value)//': nothing written but niac = 0')
      msg = ''
      call finder%find(x, h, 1, niac, pi, pj, c, stat=stat, errmsg=msg, order=bad(k))
      call check(stat == BGRID_ERROR_INVALID_ARGUMENT .and. len_trim(msg) > 0, &
                 'pairs-only find, order = '//trim(value)//': invalid argument, a message')
      msg = ''
      call finder%find_legacy(2, n, x, 1, h, 1, cap, niac, pi, pj, w, dwdx, c, stat=stat, &
                              errmsg=msg, order=bad(k))
      call check(stat == BGRID_ERROR_INVALID_ARGUMENT .and. index(msg, trim(value)) > 0, &
                 'find_legacy, order = '//trim(value)//': invalid argument, the value named')
      call check(all(pi == -7) .and. all(c == -7) .and. all(w == -7.0d0), &
                 'find_legacy, order = '//trim(value)//': nothing written')
    end do
    call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, order=BGRID_ORDER_ANY)
    call check(stat == BGRID_OK .and. niac > 0, 'a good order after bad ones: a find')
  end subroutine check_bad_order

end program test_module_order
