!> bind(C) entry points into module bgrid, so that a GoogleTest program can run the Fortran
!> path and the C path on the same data and compare them.
module module_bridge
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_char, c_null_char
  use bgrid, only: bgrid_finder
  implicit none
  private

  public :: module_find, module_release

  type(bgrid_finder), save :: finder

contains

  !> Finds pairs through the module's assumed-shape find; returns stat, and the message in
  !> errmsg (NUL-terminated, at most errlen bytes with the NUL).
  function module_find(ndim, n, x, nh, h, skf, capacity, niac, pair_i, pair_j, w, dwdx, &
                       countiac, errmsg, errlen) result(stat) bind(C, name='module_bridge_find')
    integer(c_int), value, intent(in) :: ndim, n, nh, skf, capacity, errlen
    real(c_double), intent(in) :: x(ndim, n), h(nh)
    integer(c_int), intent(out) :: niac, pair_i(capacity), pair_j(capacity), countiac(n)
    real(c_double), intent(out) :: w(capacity), dwdx(ndim, capacity)
    character(kind=c_char), intent(out) :: errmsg(errlen)
    integer(c_int) :: stat
    character(len=512) :: msg
    integer :: k, status

    msg = ''
    call finder%find(x, h, skf, niac, pair_i, pair_j, countiac, w=w, dwdx=dwdx, &
                     stat=status, errmsg=msg)
    stat = int(status, c_int)
    do k = 1, min(len_trim(msg), errlen - 1)
      errmsg(k) = msg(k:k)
    end do
    errmsg(min(len_trim(msg), errlen - 1) + 1) = c_null_char
  end function module_find

  !> Frees the module's finder.
  subroutine module_release() bind(C, name='module_bridge_release')
    call finder%destroy()
  end subroutine module_release

end module module_bridge
