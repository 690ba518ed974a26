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
c     The files live in the run directory (run.inc), data/ by default;
c     the original used ../data/.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     p(maxn), u(maxn), hsml(maxn), rho(maxn)
      integer i, d, im, ios
      character*52 star50
      parameter (star50 = '  '//
     &     '**************************************************')

c     ntotal stays 0 when neither scene is switched on.
      ntotal = 0

      if (config_input) then

        open(1, file=trim(run_dir)//'/f_xv.dat', status='old',
     &       iostat=ios)
        if (ios.ne.0) call run_fail('cannot open '//trim(run_dir)//
     &                              '/f_xv.dat')
        open(2, file=trim(run_dir)//'/f_state.dat', status='old',
     &       iostat=ios)
        if (ios.ne.0) call run_fail('cannot open '//trim(run_dir)//
     &                              '/f_state.dat')
        open(3, file=trim(run_dir)//'/f_other.dat', status='old',
     &       iostat=ios)
        if (ios.ne.0) call run_fail('cannot open '//trim(run_dir)//
     &                              '/f_other.dat')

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

        open(1, file=trim(run_dir)//'/ini_xv.dat', status='replace')
        open(2, file=trim(run_dir)//'/ini_state.dat', status='replace')
        open(3, file=trim(run_dir)//'/ini_other.dat', status='replace')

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
c     (0, 0.6].  For another n (a multiple of 5), 4n/5 particles sit on
c     the high-density side and n/5 on the other, with the same spacings,
c     mass and h, so the tube length grows as 1.2*n/400 (the bounding
c     grid paper's Table 1).  f = n/400 scales the left end -0.6, which
c     stays the book's single precision -0.6 for f = 1.
c
c     With the namelist's refine (our addition) the tube stays the
c     book's [-0.6, 0.6] and the spacings, the mass and h are divided by
c     f instead, so that n = 400 is still the book's set-up bit for bit.
c     A scene_case other than 0 then changes the states or the particles
c     (tube_case, for the hard cases).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'geom.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer i, d, nhigh
      double precision space_x, f, fl, tend

      ntotal = run_n
      nhigh = 4*ntotal/5
      f = dble(ntotal)/400.d0
      fl = f
      space_x = 0.6/80.
      if (run_refine) then
        fl = 1.d0
        space_x = space_x/f
      endif

      do i = 1, ntotal
        mass(i) = 0.75/400.
        hsml(i) = 0.015
        if (run_refine) then
          mass(i) = mass(i)/f
          hsml(i) = hsml(i)/f
        endif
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

      if (scene_case.ne.0) call tube_case(x, vx, mass, rho, p, u,
     &                                    itype, hsml, ntotal)

c     Grid limits for link_list.  The tube's ends are free: the gas
c     expands into vacuum, whose front moves at no more than
c     2c/(gamma-1) = 5.92 (left state, adiabatic c); SPH's end particles
c     are slower.  The margin lets the gas travel at 7 for the planned
c     run time: the namelist's steps, or else (steps read from stdin,
c     unknown here) 100 steps, 2.5 times the book run; geom_reach
c     widens them for a longer segment read from standard input.
      if (run_asksteps) then
        tend = 100*run_dt
      else
        tend = run_steps*run_dt
      endif
      call geom_box(ntotal, x, 7.d0*tend + 4.d0*hsml(1))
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
c     n = 40 (the default) is the book's 1 mm cavity bit for bit.  Other
c     n keep the spacing dx = 2.5e-5: xl = 1e-3*n/40 (the bounding grid
c     paper's Table 2).  With the namelist's refine (our addition) the
c     side stays 1e-3 and dx = 1e-3/n, h = dx.  A scene_case other than
c     0 then changes the particles (cavity_case, for the hard cases).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'geom.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer i, j, d, k, mp, np
      double precision xl, yl, dx, dy, pos(2)

      if (dim.ne.2) then
        call run_fail('the shear cavity needs dim = 2')
      endif

      mp = run_n
      np = run_n
      xl = 1.e-3*(dble(run_n)/40.d0)
      if (run_refine) xl = 1.e-3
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

      if (scene_case.ne.0) call cavity_case(x, vx, mass, rho, p, u,
     &                                      itype, hsml, ntotal)

c     Grid limits for link_list: the closed box [0, xl]**2 with its
c     walls, widened by 5 % of xl for particles that press into a wall.
      do d = 1, dim
        geo_min(d) = -0.05d0*xl
        geo_max(d) = xl + 0.05d0*xl
      enddo
      do d = dim+1, 3
        geo_min(d) = -1.d0
        geo_max(d) = 1.d0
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

c-----------------------------------------------------------------------
      subroutine geom_reach(ntotal, x, hsml, nsteps, dt)
c-----------------------------------------------------------------------
c     Before each run segment of the shock tube: widen the link_list
c     grid limits, where they fall short, to hold the gas for nsteps
c     more steps from where it is now (the margin of shock_tube).  The
c     limits set for the book's run and for a namelist's steps already
c     do, so those runs keep their grid; a longer segment read from
c     standard input gets the room it needs instead of "Particle out
c     of range".  The cavity's walls hold its particles: no change.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'geom.inc'
      integer ntotal, nsteps
      double precision x(dim,maxn), hsml(maxn), dt
      double precision tend, was_min(3), was_max(3)
      integer d

      if (.not.shocktube .or. ntotal.lt.1) return
      do d = 1, 3
        was_min(d) = geo_min(d)
        was_max(d) = geo_max(d)
      enddo
      tend = nsteps*dt
      call geom_box(ntotal, x, 7.d0*tend + 4.d0*hsml(1))
      do d = 1, 3
        geo_min(d) = min(geo_min(d), was_min(d))
        geo_max(d) = max(geo_max(d), was_max(d))
      enddo
      end
