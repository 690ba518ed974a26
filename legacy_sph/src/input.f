c-----------------------------------------------------------------------
      subroutine input(x, vx, mass, rho, p, u, itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     Load or generate the initial particle configuration.
c
c     x      coordinates of particles                          [out]
c     vx     velocities of particles                           [out]
c     mass   mass of particles                                 [out]
c     rho    densities of particles                            [out]
c     p      pressure of particles                             [out]
c     u      internal energy of particles                      [out]
c     itype  types of particles                                [out]
c     hsml   smoothing lengths of particles                    [out]
c     ntotal total particle number                             [out]
c
c     The files live in the run directory (run_open3), data/ by
c     default; the original used ../data/.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     p(maxn), u(maxn), hsml(maxn), rho(maxn)
      integer i, d, im
      character*52 star50
      parameter (star50 = '  '//
     &     '**************************************************')

c     ntotal stays 0 when neither scene is switched on.
      ntotal = 0

      if (config_input) then

        call run_open3('f_', '', 'old')

        write(*,*) star50
        write(*,*)'      Loading initial particle configuration...   '
        read(1,*) ntotal
        write(*,*)'      Total number of particles   ', ntotal
        write(*,*) star50
        if (ntotal.gt.maxn) call run_fail('f_xv.dat holds more '//
     &                                    'particles than maxn')
        do i = 1, ntotal
          read(1,*) im, (x(d, i),d = 1, dim), (vx(d, i),d = 1, dim)
          read(2,*) im, mass(i), rho(i), p(i), u(i)
          read(3,*) im, itype(i), hsml(i)
        enddo
        call geom_box(ntotal, x, -1.d0)

      else

        call run_open3('ini_', '', 'replace')

        if (shocktube) call shock_tube(x, vx, mass, rho, p, u,
     &                                 itype, hsml, ntotal)
        if (shearcavity) call shear_cavity(x, vx, mass, rho, p, u,
     &                                     itype, hsml, ntotal)

        do i = 1, ntotal
          write(1,1001) i, (x(d, i),d = 1, dim), (vx(d, i),d = 1, dim)
          write(2,1002) i, mass(i), rho(i), p(i), u(i)
          write(3,1003) i, itype(i), hsml(i)
        enddo
1001    format(1x, I5, 6(2x, e14.8))
1002    format(1x, I5, 7(2x, e14.8))
1003    format(1x, I5, 2x, I2, 2x, e14.8)
        write(*,*) star50
        write(*,*) '      Initial particle configuration generated   '
        write(*,*) '      Total number of particles   ', ntotal
        write(*,*) star50

      endif

      close(1)
      close(2)
      close(3)
      end

c-----------------------------------------------------------------------
      subroutine shock_tube(x, vx, mass, rho, p, u,
     &                      itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     The 1-D shock tube (Sod 1978, as set up by Liu & Liu).  Arguments
c     as for input.
c
c     With the default n = 400 this is the book's set-up bit for bit:
c     320 particles spaced 0.001875 on [-0.6, 0), 80 spaced 0.0075 on
c     (0, 0.6].  tube_size gives the run's n (a multiple of 5) with the
c     nhigh = 4n/5 particles of the high-density side, the factor fl of
c     the left end -0.6 and the divisor fr of the spacings, the mass and
c     h (fl = fr = 1 for the book's n = 400; the namelist's n and refine
c     change them).  tube_finish then applies scene_case (the hard
c     cases) and sets the grid limits of link_list.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer i, d, nhigh
      double precision space_x, fl, fr

      call tube_size(ntotal, nhigh, fl, fr)
      space_x = 0.6/80./fr

      do i = 1, ntotal
        mass(i) = 0.75/400./fr
        hsml(i) = 0.015/fr
        itype(i) = 1
        do d = 1, dim
          x(d,i) = 0.
          vx(d,i) = 0.
        enddo
      enddo

      do i = 1, nhigh
        x(1,i) = -0.6*fl + space_x/4.*(i-1)
      enddo

      do i = nhigh+1, ntotal
        x(1,i) = space_x*(i-nhigh)
      enddo

      do i = 1, ntotal
        if (x(1,i).le.1.e-8) then
          u(i) = 2.5
          rho(i) = 1.
          p(i) = 1.
        else
          u(i) = 1.795
          rho(i) = 0.25
          p(i) = 0.1795
        endif
      enddo

      call tube_finish(x, vx, mass, rho, p, u, itype, hsml, ntotal)
      end

c-----------------------------------------------------------------------
      subroutine shear_cavity(x, vx, mass, rho, p, u,
     &                        itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     The 2-D shear-driven cavity at Re = 1 (Liu & Liu).  Arguments as
c     for input.  A square of side xl holds n*n water particles at the
c     cell centres of an n*n lattice, numbered along y first; the lid
c     (virtual particles of virt_part) moves at 1e-3 m/s.
c
c     n = 40 (the default) is the book's 1 mm cavity bit for bit.
c     cavity_size gives the run's n and side xl (the namelist's n and
c     refine change them); cavity_finish then applies scene_case (the
c     hard cases) and sets the grid limits of link_list.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer i, j, d, k, mp, np
      double precision xl, yl, dx, dy, pos(2)

      if (dim.ne.2) call run_fail('the shear cavity needs dim = 2')

      call cavity_size(mp, xl)
      np = mp
      yl = xl
      dx = xl/mp
      dy = yl/np

c     pos carries the two coordinates, so that no constant index 2
c     appears for the 1-D builds that compile this routine too.
      do i = 1, mp
        do j = 1, np
          k = j + (i-1)*np
          pos(1) = (i-1)*dx + dx/2.
          pos(2) = (j-1)*dy + dy/2.
          do d = 1, dim
            x(d, k) = pos(d)
          enddo
        enddo
      enddo

      ntotal = mp*np

      do i = 1, ntotal
        do d = 1, dim
          vx(d, i) = 0.
        enddo
        rho(i) = 1000.
        mass(i) = dx*dy*rho(i)
        p(i) = 0.
        u(i) = 357.1
        itype(i) = 2
        hsml(i) = dx
      enddo

      call cavity_finish(x, vx, mass, rho, p, u, itype, hsml, ntotal,
     &                   xl)
      end
