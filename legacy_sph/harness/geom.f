c-----------------------------------------------------------------------
c     The link_list grid limits (our addition; geom.inc holds them).
c
c     geom_limits(mingridx, maxgridx)  the limits, for init_grid
c     geom_box(ntotal, x, wide)        set them around the particles
c
c     The original's init_grid took the fixed +-10 range of param.inc,
c     which makes a single cell of the 1 mm cavity; the scenes set the
c     limits instead (scene_setup.f).  This file needs of param.inc only
c     dim and maxn, so that the benchmark's legacy searches, which have
c     a param.inc of their own, can link it.
c-----------------------------------------------------------------------
      subroutine geom_limits(mingridx, maxgridx)
c-----------------------------------------------------------------------
c     mingridx, maxgridx  lower and upper limit in each direction  [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'geom.inc'
      double precision mingridx(dim), maxgridx(dim)
      integer d

      do d = 1, dim
        mingridx(d) = geo_min(d)
        maxgridx(d) = geo_max(d)
      enddo
      end

c-----------------------------------------------------------------------
      subroutine geom_box(ntotal, x, wide)
c-----------------------------------------------------------------------
c     Set the link_list grid limits (geom.inc) to the bounding box of
c     particles 1..ntotal widened by wide on every side; a negative wide
c     widens each direction by the box's own extent in it.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'geom.inc'
      integer ntotal
      double precision x(dim,maxn), wide
      double precision w
      integer i, d

      do d = 1, 3
        geo_min(d) = -1.d0
        geo_max(d) = 1.d0
      enddo
      do d = 1, dim
        if (ntotal.gt.0) then
          geo_min(d) = x(d,1)
          geo_max(d) = x(d,1)
        endif
        do i = 2, ntotal
          geo_min(d) = min(geo_min(d), x(d,i))
          geo_max(d) = max(geo_max(d), x(d,i))
        enddo
        w = wide
        if (w.lt.0.d0) w = geo_max(d) - geo_min(d)
        geo_min(d) = geo_min(d) - w
        geo_max(d) = geo_max(d) + w
      enddo
      end
