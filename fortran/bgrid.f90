!> Module bgrid: the Fortran interface to the bgrid pair finder, through ISO_C_BINDING.
!>
!> Only c_int, c_double and c_ptr cross the boundary to the C API (cpp/include/bgrid/bgrid.h).
module bgrid
  use, intrinsic :: iso_c_binding, only: c_int, c_char, c_ptr, c_associated, c_f_pointer
  implicit none
  private

  public :: bgrid_version_number, bgrid_version

  interface
    !> The linked library's version as 10000*major + 100*minor + patch.
    function bgrid_version_number() bind(C, name='bgrid_version_number') result(number)
      import :: c_int
      integer(c_int) :: number
    end function bgrid_version_number

    function c_version_string() bind(C, name='bgrid_version_string') result(str)
      import :: c_ptr
      type(c_ptr) :: str
    end function c_version_string
  end interface

contains

  !> The linked library's version as "major.minor.patch".
  function bgrid_version() result(version)
    character(len=:), allocatable :: version
    version = c_string(c_version_string())
  end function bgrid_version

  !> A copy of a NUL-terminated C string; empty for a null pointer.
  function c_string(ptr) result(str)
    type(c_ptr), intent(in) :: ptr
    character(len=:), allocatable :: str
    character(kind=c_char), pointer :: chars(:)
    integer :: n

    if (.not. c_associated(ptr)) then
      str = ''
      return
    end if
    call c_f_pointer(ptr, chars, [huge(0)])
    n = 0
    do while (chars(n + 1) /= achar(0))
      n = n + 1
    end do
    allocate (character(len=n) :: str)
    str = transfer(chars(1:n), str)
  end function c_string

end module bgrid
