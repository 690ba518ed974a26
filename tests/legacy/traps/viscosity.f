c-----------------------------------------------------------------------
      subroutine viscosity(ntotal, itype, x, rho, eta)
c-----------------------------------------------------------------------
c     Trap for viscosity: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, itype(maxn)
      double precision x(dim,maxn), rho(maxn), eta(maxn)
      write(0,'(a)') ' trap: viscosity entered'
      call exit(3)
      end
