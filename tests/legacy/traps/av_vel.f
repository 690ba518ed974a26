c-----------------------------------------------------------------------
      subroutine av_vel(ntotal, mass, niac, pair_i, pair_j, w, vx, rho,
     &           av)
c-----------------------------------------------------------------------
c     Trap for av_vel: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision mass(maxn), w(max_interaction), vx(dim,maxn),
     &     rho(maxn), av(dim,maxn)
      write(0,'(a)') ' trap: av_vel entered'
      call exit(3)
      end
