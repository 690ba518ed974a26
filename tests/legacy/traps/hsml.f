c-----------------------------------------------------------------------
      subroutine h_upgrade(dt, ntotal, mass, vx, rho, niac, pair_i,
     &           pair_j, dwdx, hsml)
c-----------------------------------------------------------------------
c     Trap for h_upgrade: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision mass(maxn), vx(dim, maxn), rho(maxn),
     &     dwdx(dim, max_interaction), hsml(maxn), dt
      write(0,'(a)') ' trap: h_upgrade entered'
      call exit(3)
      end
