c-----------------------------------------------------------------------
      subroutine direct_find(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     bgrid drop-in for the legacy direct_find that keeps the program's
c     own kernel: the library finds the pairs (the same pairs, in the
c     same order, as the legacy direct_find), then the program's kernel
c     routine gives w and dwdx of each pair.  Arguments, statistics,
c     messages and stop as the legacy direct_find; see ../direct_find.f
c     (also for BGRID_ORDER=any, which changes the order of the pairs).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml(maxn), x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)

      call bgrid_dropin_find(1, ntotal, ntotal, hsml, x, 1, niac,
     &     pair_i, pair_j, w, dwdx, countiac)
      call bgrid_own_kernel(ntotal, hsml, x, niac, pair_i, pair_j,
     &     w, dwdx)
      call bgrid_dropin_stats(itimestep, ntotal, niac, countiac)
      end
