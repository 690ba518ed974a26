c-----------------------------------------------------------------------
      subroutine time_elapsed(s)
c-----------------------------------------------------------------------
c     Wall-clock time in seconds, for differences only.  The original
c     called rtc() of the Compaq/Digital Visual Fortran library (seconds
c     since 1970); system_clock is standard and has an arbitrary origin,
c     which is all that "Elapsed CPU time" (a wall time) needs.
c
c     s : the current clock reading in seconds                    [out]
c-----------------------------------------------------------------------
      implicit none
      double precision s
      integer*8 count, rate

      call system_clock(count, rate)
      s = dble(count)/dble(rate)
      end
