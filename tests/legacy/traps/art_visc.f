c-----------------------------------------------------------------------
      subroutine art_visc(ntotal, hsml, mass, x, vx, niac, rho, c,
     &           pair_i, pair_j, w, dwdx, dvxdt, dedt)
c-----------------------------------------------------------------------
c     Trap for art_visc: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), c(maxn), w(max_interaction),
     &     dwdx(dim,max_interaction), dvxdt(dim,maxn), dedt(maxn)
      write(0,'(a)') ' trap: art_visc entered'
      call exit(3)
      end
