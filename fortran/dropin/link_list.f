c-----------------------------------------------------------------------
      subroutine link_list(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     bgrid drop-in for the legacy link_list: the same arguments, one
c     smoothing length hsml for all particles, and no grid to size and
c     no range to stay in.  A pair (i,j), i < j, is accepted when
c     |x_i - x_j| < scale_k*hsml, strictly.  The pairs come in
c     direct_find's order (i, then j ascending), so with a uniform h a
c     program gets the same answers from either routine.  w and dwdx
c     come from the library's copy of the legacy kernel.  The
c     statistics and the overflow message and stop are the legacy ones.
c     BGRID_ORDER=any changes the order as for direct_find.
c
c     itimestep current time step number (statistics only)        [in]
c     ntotal    number of particles (real and virtual)            [in]
c     hsml      the smoothing length of every particle            [in]
c     x         coordinates of all particles                      [in]
c     niac ... countiac: as for direct_find                      [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml, x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)
      double precision h(1)

      h(1) = hsml
      call bgrid_dropin_find(2, ntotal, 1, h, x, 0, niac,
     &     pair_i, pair_j, w, dwdx, countiac)
      call bgrid_dropin_stats(itimestep, ntotal, niac, countiac)
      end
