c-----------------------------------------------------------------------
      subroutine art_heat(ntotal, hsml, mass, x, vx, niac, rho, u, c,
     &           pair_i, pair_j, w, dwdx, dedt)
c-----------------------------------------------------------------------
c     Trap for art_heat: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), u(maxn), c(maxn),
     &     w(max_interaction), dwdx(dim,max_interaction), dedt(maxn)
      write(0,'(a)') ' trap: art_heat entered'
      call exit(3)
      end
