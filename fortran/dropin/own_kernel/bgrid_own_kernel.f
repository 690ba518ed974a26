c-----------------------------------------------------------------------
      subroutine bgrid_own_kernel(nh, hsml, x, niac, pair_i, pair_j,
     &           w, dwdx)
c-----------------------------------------------------------------------
c     w and dwdx of every pair from the program's own kernel routine,
c     for programs whose kernel differs from the legacy one.  The
c     distance and the h are computed exactly as the legacy searches
c     compute them before they call kernel, so with the legacy kernel
c     the values are the same bits as the library's.
c
c     nh       ntotal: mean h of the pair; 1: hsml(1)        [in]
c     hsml     smoothing lengths                             [in]
c     x        coordinates                                   [in]
c     niac, pair_i, pair_j: the pair list                    [in]
c     w, dwdx  kernel value and gradient of each pair       [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer nh, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision hsml(*), x(dim, maxn), w(max_interaction),
     &     dwdx(dim, max_interaction)
      integer i, j, k, d
      double precision dxiac(dim), driac, r, mhsml, tdwdx(dim)

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        driac = 0.0
        do d = 1, dim
          dxiac(d) = x(d,i) - x(d,j)
          driac = driac + dxiac(d)*dxiac(d)
        enddo
        if (nh .eq. 1) then
          mhsml = hsml(1)
        else
          mhsml = (hsml(i)+hsml(j))/2.
        endif
        r = sqrt(driac)
        call kernel(r, dxiac, mhsml, w(k), tdwdx)
        do d = 1, dim
          dwdx(d,k) = tdwdx(d)
        enddo
      enddo
      end
