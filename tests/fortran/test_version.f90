!> The Fortran module reaches the C++ library: the version number and the version string that
!> come through ISO_C_BINDING agree with each other.
program test_version
  use bgrid, only: bgrid_version_number, bgrid_version
  use bgrid_test_check, only: check, check_equal, check_finish
  implicit none
  integer :: major, minor, patch, ios
  character(len=:), allocatable :: version
  character(len=32) :: expected

  version = bgrid_version()
  call check(len(version) >= 5, 'version string "'//version//'" looks like major.minor.patch')

  major = bgrid_version_number() / 10000
  minor = mod(bgrid_version_number() / 100, 100)
  patch = mod(bgrid_version_number(), 100)
  write (expected, '(i0,".",i0,".",i0)', iostat=ios) major, minor, patch
  call check_equal(ios, 0, 'formatting the version number')
  call check_equal(version, trim(expected), 'version string against version number')
  ! A main program's allocatables are saved, so they live until exit unless freed here.
  deallocate (version)

  call check_finish()
end program test_version
