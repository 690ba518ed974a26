!> The O(N^2) oracle of the Fortran tests: the legacy direct_find contract, written literally.
module pair_oracle
  implicit none
  private

  public :: brute_force_pairs, random_points, lattice_points

contains

  !> All pairs i < j with sqrt(sum_d (x(d,i)-x(d,j))**2) < scale_k*hbar, in direct_find's order.
  !> hbar = (h(i)+h(j))/2. when nh = n, h(1) when nh = 1.
  subroutine brute_force_pairs(ndim, n, x, nh, h, skf, niac, pair_i, pair_j, countiac)
    integer, intent(in) :: ndim, n, nh, skf
    double precision, intent(in) :: x(ndim, n), h(nh)
    integer, intent(out) :: niac
    integer, intent(out) :: pair_i(:), pair_j(:), countiac(n)
    integer :: i, j, d, scale_k
    double precision :: dx, r2, hbar

    scale_k = 3
    if (skf == 1) scale_k = 2
    niac = 0
    countiac = 0
    do i = 1, n - 1
      do j = i + 1, n
        r2 = 0.0d0
        do d = 1, ndim
          dx = x(d, i) - x(d, j)
          r2 = r2 + dx*dx
        end do
        if (nh == 1) then
          hbar = h(1)
        else
          hbar = (h(i) + h(j))/2.
        end if
        if (sqrt(r2) < scale_k*hbar) then
          niac = niac + 1
          if (niac <= size(pair_i)) then
            pair_i(niac) = i
            pair_j(niac) = j
          end if
          countiac(i) = countiac(i) + 1
          countiac(j) = countiac(j) + 1
        end if
      end do
    end do
  end subroutine brute_force_pairs

  !> n uniform random points in [0, side)**ndim, from a fixed seed.
  subroutine random_points(ndim, n, side, seed, x)
    integer, intent(in) :: ndim, n, seed
    double precision, intent(in) :: side
    double precision, intent(out) :: x(ndim, n)
    integer, allocatable :: s(:)
    integer :: k

    call random_seed(size=k)
    allocate (s(k))
    s = seed + 7919*[(k, k=1, size(s))]
    call random_seed(put=s)
    call random_number(x)
    x = side*x
  end subroutine random_points

  !> A lattice of m points per axis with the given spacing, numbered with axis 1 fastest.
  subroutine lattice_points(ndim, m, spacing, x)
    integer, intent(in) :: ndim, m
    double precision, intent(in) :: spacing
    double precision, intent(out) :: x(ndim, m**ndim)
    integer :: k, d, rest

    do k = 1, m**ndim
      rest = k - 1
      do d = 1, ndim
        x(d, k) = spacing*mod(rest, m)
        rest = rest/m
      end do
    end do
  end subroutine lattice_points

end module pair_oracle
