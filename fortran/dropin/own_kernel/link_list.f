c-----------------------------------------------------------------------
      subroutine link_list(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     bgrid drop-in for the legacy link_list that keeps the program's
c     own kernel: the library finds the pairs for the one smoothing
c     length hsml (in direct_find's order), then the program's kernel
c     routine gives w and dwdx of each pair.  Arguments, statistics,
c     messages and stop as the legacy link_list; see ../link_list.f.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml, x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)
      double precision h(1)

      h(1) = hsml
      call bgrid_dropin_find(2, ntotal, 1, h, x, 1, niac,
     &     pair_i, pair_j, w, dwdx, countiac)
      call bgrid_own_kernel(1, h, x, niac, pair_i, pair_j, w, dwdx)
      call bgrid_dropin_stats(itimestep, ntotal, niac, countiac)
      end
