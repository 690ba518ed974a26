!> A minimal check helper for the Fortran test programs: every failed check prints where and
!> what, and check_finish stops with a non-zero exit status if any check failed.
module bgrid_test_check
  implicit none
  private

  public :: check, check_equal, check_finish

  integer, save :: n_checks = 0
  integer, save :: n_failed = 0

  interface check_equal
    module procedure check_equal_int, check_equal_str
  end interface check_equal

contains

  !> Records one check; prints the message when the condition is false.
  subroutine check(condition, message)
    logical, intent(in) :: condition
    character(len=*), intent(in) :: message
    n_checks = n_checks + 1
    if (.not. condition) then
      n_failed = n_failed + 1
      write (*, '(a,a)') 'FAILED: ', message
    end if
  end subroutine check

  subroutine check_equal_int(actual, expected, message)
    integer, intent(in) :: actual, expected
    character(len=*), intent(in) :: message
    character(len=64) :: detail
    write (detail, '(a,i0,a,i0)') ': got ', actual, ', expected ', expected
    call check(actual == expected, message//trim(detail))
  end subroutine check_equal_int

  subroutine check_equal_str(actual, expected, message)
    character(len=*), intent(in) :: actual, expected
    character(len=*), intent(in) :: message
    call check(actual == expected, message//': got "'//actual//'", expected "'//expected//'"')
  end subroutine check_equal_str

  !> Prints the tally and stops with status 1 if any check failed.
  subroutine check_finish()
    write (*, '(i0,a,i0,a)') n_checks - n_failed, ' of ', n_checks, ' checks passed'
    if (n_failed > 0) error stop 1
    if (n_checks == 0) error stop 'no checks were run'
  end subroutine check_finish

end module bgrid_test_check
