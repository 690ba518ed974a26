c-----------------------------------------------------------------------
      subroutine init_grid(ntotal, hsml, grid, ngridx, ghsmlx,
     &           maxgridx, mingridx, dgeomx)
c-----------------------------------------------------------------------
c     Set up the sorting grid of link_list.
c
c     ntotal   number of particles                                [in]
c     hsml     smoothing length                                   [in]
c     grid     the cells, emptied (0)                            [out]
c     ngridx   number of cells in each direction                 [out]
c     ghsmlx   cells to search on each side of a particle's cell [out]
c     maxgridx upper limit of the grid                           [out]
c     mingridx lower limit of the grid                           [out]
c     dgeomx   extent of the grid                                [out]
c
c     About nppg = 3 particles per cell on average.  The limits are
c     the scene's (geom_limits), not the fixed +-10 of param.inc, and
c     the reach ghsmlx counts the kernel support scale_k*hsml, so that
c     every pair closer than the support lies in the searched cells; the
c     original counted hsml alone and lost pairs on fine grids.
c     maxngx, maxngy, maxngz come from param.inc.  The cell counts are
c     worked out in the 3-vectors dg, ng (padded with 1), so that the
c     branches of the other dimensions carry no index beyond dim.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, grid(maxngx,maxngy,maxngz), ngridx(dim),
     &     ghsmlx(dim)
      double precision hsml, maxgridx(dim), mingridx(dim), dgeomx(dim)
      integer i, j, k, d, maxng(3), ng(3), scale_k
      double precision dg(3)
      double precision nppg
      parameter (nppg = 3.e0)

      if (skf.eq.1) then
        scale_k = 2
      else if (skf.eq.2) then
        scale_k = 3
      else if (skf.eq.3) then
        scale_k = 3
      endif

      maxng(1) = maxngx
      maxng(2) = maxngy
      maxng(3) = maxngz

c     Range of the grid, from the scene:

      call geom_limits(mingridx, maxgridx)
      do d = 1, dim
        dgeomx(d) = maxgridx(d) - mingridx(d)
        if (.not.(dgeomx(d).gt.0.d0)) then
          print *,' >>> ERROR <<< : link_list grid has no extent in ',
     &            'direction ', d
          stop
        endif
      enddo

c     Number of grid cells in x-, y- and z-direction:

      do d = 1, 3
        dg(d) = 1.d0
        ng(d) = 1
      enddo
      do d = 1, dim
        dg(d) = dgeomx(d)
      enddo

      if (dim.eq.1) then
        ng(1) = min(int(ntotal/nppg) + 1,maxng(1))
      else if (dim.eq.2) then
        ng(1) = min(int(sqrt(ntotal*dg(1)/(dg(2)*nppg))) + 1,maxng(1))
        ng(2) = min(int(ng(1)*dg(2)/dg(1)) + 1,maxng(2))
      else if (dim.eq.3) then
        ng(1) = min(int((ntotal*dg(1)*dg(1)/(dg(2)*dg(3)*nppg))
     &          **(1.e0/3.e0)) + 1,maxng(1))
        ng(2) = min(int(ng(1)*dg(2)/dg(1)) + 1,maxng(2))
        ng(3) = min(int(ng(1)*dg(3)/dg(1)) + 1,maxng(3))
      endif
      do d = 1, dim
        ngridx(d) = ng(d)
      enddo

c     Cells to search in each direction: the kernel support in cells.

      do d = 1, dim
        ghsmlx(d) = int(real(ngridx(d))*scale_k*hsml/dgeomx(d)) + 1
      enddo

      do k = 1, ng(3)
        do j = 1, ng(2)
          do i = 1, ng(1)
            grid(i,j,k) = 0
          enddo
        enddo
      enddo
      end
