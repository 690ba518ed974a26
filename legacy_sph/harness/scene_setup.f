c-----------------------------------------------------------------------
c     The scenes' sizes and grid limits (our addition).  The book's
c     shock_tube, shear_cavity, virt_part (src/) and ext_force call
c     these instead of their hard-wired 400 particles, 40 per side and
c     1 mm, so that the namelist's n and refine scale them:
c
c     tube_size(ntotal, nhigh, fl, fr)     shock tube: particle counts
c                                          and scale factors
c     tube_finish(x, ..., ntotal)          shock tube: hard case, grid
c     cavity_size(mp, xl)                  cavity: particles per side
c                                          and side length
c     cavity_finish(x, ..., ntotal, xl)    cavity: hard case, grid
c     wall_r0(rr0)                         cavity: wall force reach
c     geom_reach(ntotal, x, hsml, nsteps, dt)
c                                          shock tube: grid for the
c                                          next run segment
c
c     With the defaults every value is the book's, bit for bit.
c-----------------------------------------------------------------------
      subroutine tube_size(ntotal, nhigh, fl, fr)
c-----------------------------------------------------------------------
c     ntotal  all particles (the namelist's n, 400 by default)     [out]
c     nhigh   particles of the high-density side, 4n/5             [out]
c     fl      factor of the left end -0.6: n/400, or 1 with refine [out]
c     fr      divisor of the spacings, the mass and h: 1, or n/400
c             with refine                                          [out]
c
c     Without refine the tube grows with n (the bounding grid paper's
c     Table 1) at the book's spacings; with refine it stays the book's
c     [-0.6, 0.6] and the spacings shrink.  n = 400 gives fl = fr = 1.
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      integer ntotal, nhigh
      double precision fl, fr, f

      ntotal = run_n
      nhigh = 4*ntotal/5
      f = dble(ntotal)/400.d0
      fl = f
      fr = 1.d0
      if (run_refine) then
        fl = 1.d0
        fr = f
      endif
      end

c-----------------------------------------------------------------------
      subroutine tube_finish(x, vx, mass, rho, p, u, itype, hsml,
     &           ntotal)
c-----------------------------------------------------------------------
c     After the book's shock tube set-up: the namelist's h_factor, the
c     hard case of scene_case (tube_case, which may append particles:
c     ntotal is in/out), then the grid limits for link_list.  Arguments
c     as for shock_tube.
c
c     h_factor replaces the book's h = 0.015/fr, 8 left spacings, by
c     h_factor left spacings, written as the book's h times h_factor/8:
c     h_factor = 8 then keeps the book's bits (h_factor times the
c     spacing as shock_tube computes it, 0.6/80 in single precision,
c     would differ in the last bits: 0.6/80 rounds up, 0.015 down).
c
c     The tube's ends are free: the gas expands into vacuum, whose front
c     moves at no more than 2c/(gamma-1) = 5.92 (left state, adiabatic
c     c); SPH's end particles are slower.  The margin lets the gas
c     travel at 7 for the planned run time: the namelist's steps, or
c     else (steps read from stdin, unknown here) 100 steps, 2.5 times
c     the book run; geom_reach widens the limits for a longer segment
c     read from standard input.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      double precision tend, fl, fr
      integer i, nt, nhigh

      if (run_hfac.ne.-huge(1.d0)) then
        call tube_size(nt, nhigh, fl, fr)
        do i = 1, ntotal
          hsml(i) = (0.015/fr)*(run_hfac/8.d0)
        enddo
      endif
      if (scene_case.ne.0) call tube_case(x, vx, mass, rho, p, u,
     &                                    itype, hsml, ntotal)
      if (run_asksteps) then
        tend = 100*run_dt
      else
        tend = run_steps*run_dt
      endif
      call geom_box(ntotal, x, 7.d0*tend + 4.d0*hsml(1))
      end

c-----------------------------------------------------------------------
      subroutine cavity_size(mp, xl)
c-----------------------------------------------------------------------
c     mp  particles per side (the namelist's n, 40 by default)     [out]
c     xl  side of the cavity: 1e-3*n/40, or 1e-3 with refine       [out]
c
c     Without refine the spacing stays the book's 2.5e-5 (the bounding
c     grid paper's Table 2); with refine the side stays 1 mm.  The
c     virtual particles (virt_part) follow the same size.
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      integer mp
      double precision xl

      mp = run_n
      xl = 1.e-3*(dble(run_n)/40.d0)
      if (run_refine) xl = 1.e-3
      end

c-----------------------------------------------------------------------
      subroutine cavity_finish(x, vx, mass, rho, p, u, itype, hsml,
     &           ntotal, xl)
c-----------------------------------------------------------------------
c     After the book's cavity set-up: the hard case of scene_case
c     (cavity_case, which may append particles: ntotal is in/out), then
c     the grid limits for link_list, the closed box [0, xl]**2 with its
c     walls widened by 5 % of xl for particles that press into a wall.
c     Arguments as for shear_cavity; xl is the side.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'geom.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn), xl
      integer d

      if (scene_case.ne.0) call cavity_case(x, vx, mass, rho, p, u,
     &                                      itype, hsml, ntotal)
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
      subroutine wall_r0(rr0)
c-----------------------------------------------------------------------
c     rr0  reach of the wall force: the book's 1.25e-5 in, scaled
c          by 40/n with refine out                             [in/out]
c
c     r0 is half the book cavity's spacing, hard-coded in the original.
c     With refine the spacing is 1e-3/n, and a fixed r0 would reach past
c     the first fluid row at n > 40; n = 40 keeps the same bits.
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      double precision rr0

      if (run_refine) rr0 = rr0*(40.d0/dble(run_n))
      end

c-----------------------------------------------------------------------
      subroutine geom_reach(ntotal, x, hsml, nsteps, dt)
c-----------------------------------------------------------------------
c     Before each run segment of the shock tube: widen the link_list
c     grid limits, where they fall short, to hold the gas for nsteps
c     more steps from where it is now (the margin of tube_finish).  The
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

c-----------------------------------------------------------------------
      subroutine water_sound(c)
c-----------------------------------------------------------------------
c     The artificial water's sound speed (p_art_water's literal
c     c = 0.01) times the namelist's sound_scale.  At the default 1 it
c     is left alone, so that the book runs keep every byte; another
c     factor makes the flow less compressible (the density error goes
c     as (U/c)**2) at the price of a smaller stable time step.
c
c     c  sound velocity                                        [in/out]
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      double precision c

      if (run_cscale.ne.1.d0) c = c*run_cscale
      end
