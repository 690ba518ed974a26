! The free-form time_print of the real-layout test (real_layout.cmake): many Liu & Liu programs
! carry their timing routines as .f90 files beside the fixed-form ones, and the README's build
! snippets must compile them too. It prints what legacy_sph's time_print.f prints.
subroutine time_print
  implicit none
  character(len=8) :: datstr
  character(len=10) :: timstr

  call date_and_time(datstr, timstr)
  write (*, '(/a)') '                  Date = '//datstr(7:8)//'/'//datstr(5:6)//'/'// &
    datstr(1:4)
  write (*, '(a)') '                  Time = '//timstr(1:2)//':'//timstr(3:4)//':'// &
    timstr(5:10)
  write (*, *)
end subroutine time_print
