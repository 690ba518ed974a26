c-----------------------------------------------------------------------
      subroutine grid_geom(i, x, ngridx, maxgridx, mingridx, dgeomx,
     &           xgcell)
c-----------------------------------------------------------------------
c     Cell of particle i in the sorting grid of link_list.
c
c     i        index of the particle (for the message only)       [in]
c     x        position of the particle                           [in]
c     ngridx   number of cells in each direction                  [in]
c     maxgridx upper limit of the grid                            [in]
c     mingridx lower limit of the grid                            [in]
c     dgeomx   extent of the grid                                 [in]
c     xgcell   cell indices (1 in the directions beyond dim)     [out]
c
c     A particle exactly on the upper limit would get cell ngridx+1,
c     which init_grid never empties and link_list never searches (the
c     original's defect); it is put into cell ngridx.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer i, ngridx(dim), xgcell(3)
      double precision x(dim), maxgridx(dim), mingridx(dim),
     &     dgeomx(dim)
      integer d

      do d = 1, 3
        xgcell(d) = 1
      enddo

      do d = 1, dim
        if ((x(d).gt.maxgridx(d)).or.(x(d).lt.mingridx(d))) then
          print *,' >>> ERROR <<< : Particle out of range'
          print *,'    Particle position: x(',i,d,') = ',x(d)
          print *,'    Range: [xmin,xmax](D=',d,') = [',
     &            mingridx(d),',',maxgridx(d),']'
          stop
        else
          xgcell(d) = int(real(ngridx(d))/dgeomx(d)*(x(d)-mingridx(d))
     &                + 1.e0)
          if (xgcell(d).gt.ngridx(d)) xgcell(d) = ngridx(d)
        endif
      enddo
      end
