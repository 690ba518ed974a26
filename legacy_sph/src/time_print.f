c-----------------------------------------------------------------------
      subroutine time_print
c-----------------------------------------------------------------------
c     Print the date and the time of day, as the original does.  Fixed
c     form with the standard date_and_time, in place of the original's
c     free-form file.
c-----------------------------------------------------------------------
      implicit none
      character*8 datstr
      character*10 timstr

      call date_and_time(datstr, timstr)
      write(*,'(/a)') '                  Date = '//datstr(7:8)//'/'//
     &                datstr(5:6)//'/'//datstr(1:4)
      write(*,'(a)') '                  Time = '//timstr(1:2)//':'//
     &               timstr(3:4)//':'//timstr(5:10)
      write(*,*)
      end
