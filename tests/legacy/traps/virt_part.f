c-----------------------------------------------------------------------
      subroutine virt_part(itimestep, ntotal, nvirt, hsml, mass, x, vx,
     &           rho, u, p, itype)
c-----------------------------------------------------------------------
c     Trap for virt_part: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, nvirt, itype(maxn)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), u(maxn), p(maxn)
      write(0,'(a)') ' trap: virt_part entered'
      call exit(3)
      end
