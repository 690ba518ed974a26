c-----------------------------------------------------------------------
      subroutine ext_force(ntotal, mass, x, niac, pair_i, pair_j, itype,
     &           hsml, dvxdt)
c-----------------------------------------------------------------------
c     Trap for ext_force: a scene that switches this effect off must never
c     call it.  Exit status 3.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), itype(maxn)
      double precision mass(maxn), x(dim,maxn), hsml(maxn),
     &     dvxdt(dim,maxn)
      write(0,'(a)') ' trap: ext_force entered'
      call exit(3)
      end
