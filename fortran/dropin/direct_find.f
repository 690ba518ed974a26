c-----------------------------------------------------------------------
      subroutine direct_find(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     bgrid drop-in for the legacy direct_find: the same arguments and
c     the same pair list, bit for bit and in the same order (i, then j
c     ascending), found with the bounding grid in O(ntotal) instead of
c     all pairs.  A pair (i,j), i < j, is accepted when
c     |x_i - x_j| < scale_k*(hsml(i)+hsml(j))/2, strictly; w and dwdx
c     come from the library's copy of the legacy kernel (skf of
c     param.inc).  The statistics and the overflow message and stop
c     are the legacy ones.  With the environment variable BGRID_ORDER
c     set to "any", the same pairs (same w, dwdx, countiac) come in the
c     order the library finds fastest; see bgrid_dropin.f.
c
c     itimestep current time step number (statistics only)        [in]
c     ntotal    number of particles (real and virtual)            [in]
c     hsml      smoothing lengths                                 [in]
c     x         coordinates of all particles                      [in]
c     niac      number of interaction pairs                      [out]
c     pair_i    first particle of each pair (the smaller index)  [out]
c     pair_j    second particle of each pair                     [out]
c     w         kernel value of each pair, with the mean h       [out]
c     dwdx      gradient of the kernel with respect to x_i       [out]
c     countiac  number of pairs of each particle                 [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml(maxn), x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)

      call bgrid_dropin_find(1, ntotal, ntotal, hsml, x, 0, niac,
     &     pair_i, pair_j, w, dwdx, countiac)
      call bgrid_dropin_stats(itimestep, ntotal, niac, countiac)
      end
