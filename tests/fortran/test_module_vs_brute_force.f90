!> Module bgrid against the Fortran brute force: the pair lists (order included) and counts in
!> 1, 2 and 3 dimensions, every kernel, uniform and per-particle h, random and lattice points
!> (a lattice puts many pairs exactly at the cutoff), several divisions, both find forms; and
!> in 2-D with the cubic spline, w and dwdx bit for bit against the legacy Fortran kernel.
program test_module_vs_brute_force
  use bgrid, only: bgrid_finder, BGRID_OK
  use pair_oracle, only: brute_force_pairs, random_points, lattice_points
  use bgrid_test_check, only: check, check_equal, check_finish
  implicit none
  integer, parameter :: cap = 200000
  type(bgrid_finder) :: finder
  integer :: ndim, skf, nh, m, n
  character(len=80) :: label
  double precision, allocatable :: x(:, :), h(:)

  do ndim = 1, 3
    do skf = 1, 3
      do nh = 0, 1
        ! Random points, about 10 to 40 neighbours each.
        n = 400
        allocate (x(ndim, n), h(n))
        call random_points(ndim, n, 1.0d0, 11*ndim + skf, x)
        call random_points(1, n, 1.0d0, 5, h)
        h = (0.5d0 + h)*(4.0d0/n)**(1.0d0/ndim)
        if (nh == 1) h = h(1)
        write (label, '(a,i0,a,i0,a,a)') 'random dim=', ndim, ' skf=', skf, ' h=', &
          merge('uniform     ', 'per particle', nh == 1)
        call compare(x, h, merge(1, n, nh == 1), skf, trim(label))
        deallocate (x, h)
      end do
      ! A lattice with a power-of-two spacing and h = spacing: every pair 2 (cubic) or 3 spacings
      ! apart sits exactly at the cutoff, so < and <= differ.
      m = merge(300, merge(18, 7, ndim == 2), ndim == 1)
      n = m**ndim
      allocate (x(ndim, n), h(n))
      call lattice_points(ndim, m, 0.125d0, x)
      h = 0.125d0
      write (label, '(a,i0,a,i0)') 'lattice dim=', ndim, ' skf=', skf
      call compare(x, h, n, skf, trim(label))
      deallocate (x, h)
    end do
  end do

  call check_kernel_values()
  call check_finish()

contains

  subroutine compare(x, h, nh, skf, label)
    double precision, intent(in) :: x(:, :), h(:)
    integer, intent(in) :: nh, skf
    character(len=*), intent(in) :: label
    integer :: n, ndim, niac_ref, niac, stat, k
    integer, allocatable :: pi_ref(:), pj_ref(:), c_ref(:), pi(:), pj(:), c(:)
    double precision, allocatable :: w(:), dwdx(:, :)
    double precision, allocatable :: xbig(:, :)
    integer :: divisions(3, 4)
    character(len=200) :: msg

    ndim = size(x, 1)
    n = size(x, 2)
    allocate (pi_ref(cap), pj_ref(cap), c_ref(n), pi(cap), pj(cap), c(n))
    allocate (w(cap), dwdx(ndim, cap))
    call brute_force_pairs(ndim, n, x, nh, h, skf, niac_ref, pi_ref, pj_ref, c_ref)
    call check(niac_ref >= n - 1, label//': the oracle finds pairs')

    divisions = reshape([0, 0, 0, 1, 1, 1, 7, 3, 2, 1000, 999, 50], [3, 4])
    do k = 1, 4
      call finder%set_divisions(divisions(1:ndim, k))
      msg = ''
      call finder%find(x, h(1:nh), skf, niac, pi, pj, c, w=w, dwdx=dwdx, stat=stat, errmsg=msg)
      call check_equal(stat, BGRID_OK, label//': find status '//trim(msg))
      call check_equal(niac, niac_ref, label//': pair count')
      call check(all(pi(1:niac_ref) == pi_ref(1:niac_ref)) .and. &
                 all(pj(1:niac_ref) == pj_ref(1:niac_ref)), label//': pairs in direct_find order')
      call check(all(c == c_ref), label//': countiac')
    end do

    ! Pairs-only mode (no w, dwdx) and the legacy form on a larger x(dim, maxn) array.
    call finder%set_divisions([(0, k=1, ndim)])
    call finder%find(x, h(1:nh), skf, niac, pi, pj, c, stat=stat)
    call check(stat == BGRID_OK .and. niac == niac_ref .and. all(pi(1:niac) == pi_ref(1:niac)), &
               label//': pairs-only mode')
    allocate (xbig(ndim, n + 17))
    xbig = huge(1.0d0)
    xbig(:, 1:n) = x
    call finder%find_legacy(ndim, n, xbig, nh, h, skf, cap, niac, pi, pj, w, dwdx, c, stat=stat)
    call check(stat == BGRID_OK .and. niac == niac_ref .and. all(pj(1:niac) == pj_ref(1:niac)) &
               .and. all(c == c_ref), label//': legacy form with x(dim, maxn)')
  end subroutine compare

  ! 2-D cubic spline: w and dwdx of the module against the legacy kernel, bit for bit.
  subroutine check_kernel_values()
    integer, parameter :: n = 600
    double precision :: x(2, n), h(n), dx(2), r, wk, dwk(2), hbar
    integer :: c(n), niac, k, bad
    integer, allocatable :: pi(:), pj(:)
    double precision, allocatable :: w(:), dwdx(:, :)
    external :: kernel

    allocate (pi(cap), pj(cap), w(cap), dwdx(2, cap))

    call random_points(2, n, 1.0d0, 99, x)
    call random_points(1, n, 1.0d0, 98, h)
    h = (0.5d0 + h)*0.03d0
    call finder%find(x, h, 1, niac, pi, pj, c, w=w, dwdx=dwdx)
    call check(niac > 1000, 'kernel check: enough pairs')
    bad = 0
    do k = 1, niac
      dx = x(:, pi(k)) - x(:, pj(k))
      r = sqrt((0.0d0 + dx(1)*dx(1)) + dx(2)*dx(2))
      hbar = (h(pi(k)) + h(pj(k)))/2.
      call kernel(r, dx, hbar, wk, dwk)
      if (transfer(wk, 0_8) /= transfer(w(k), 0_8) .or. &
          any(transfer(dwk, [0_8]) /= transfer(dwdx(:, k), [0_8]))) bad = bad + 1
    end do
    call check_equal(bad, 0, 'pairs whose w or dwdx differ in any bit from the legacy kernel')
  end subroutine check_kernel_values

end program test_module_vs_brute_force
