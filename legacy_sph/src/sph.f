c-----------------------------------------------------------------------
      program SPH
c-----------------------------------------------------------------------
c     SPH driver in the style of Liu & Liu (2003).  The scene and every
c     switch come from param.inc; the run (size, dt, steps, output
c     directory) from an optional namelist file (run_begin, our
c     harness), and the step count from it or from standard input
c     (run_segment checks the count and readies the grid for it).
c
c     x      coordinates of particles                       [in/out]
c     vx     velocities of particles                        [in/out]
c     mass   mass of particles                                  [in]
c     rho    densities of particles                         [in/out]
c     p      pressure of particles                          [in/out]
c     u      internal energy of particles                   [in/out]
c     c      sound velocity of particles (never set here)      [out]
c     s      entropy of particles (not used)                   [out]
c     e      total energy of particles (not used)              [out]
c     itype  types of particles: 1 ideal gas, 2 water,
c            negative for virtual particles                 [in/out]
c     hsml   smoothing lengths of particles                 [in/out]
c     ntotal total number of real particles                    [out]
c     dt     time step                                          [in]
c
c     The arrays are SAVEd (static), so that the cavity's million
c     particles never sit on the stack.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer ntotal, itype(maxn), maxtimestep, yesorno, ios
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), s(maxn), e(maxn),
     &     hsml(maxn), dt, s1, s2
      save x, vx, mass, rho, p, u, c, s, e, hsml, itype
      character*53 stars
      parameter (stars = '  '//
     &     '***************************************************')

      call run_begin(dt)
      call time_print
      call time_elapsed(s1)
      call part_effects

      call input(x, vx, mass, rho, p, u, itype, hsml, ntotal)

1     continue
      if (run_asksteps) then
        write(*,*) stars
        write(*,*)'          Please input the maximal time steps '
        write(*,*) stars
        read(*,*,iostat=ios) maxtimestep
      endif
      call run_segment(maxtimestep, ios, ntotal, x, hsml, dt)

      call time_integration(x, vx, mass, rho, p, u, c, s, e, itype,
     &     hsml, ntotal, maxtimestep, dt)
      call output(x, vx, mass, rho, p, u, c, itype, hsml, ntotal)

c     With a namelist the run is one segment; without, it goes on as
c     long as the answer is not 0.  The end of standard input counts as
c     the answer 0.
      if (.not.run_nml) then
        write(*,*) stars
        write(*,*) 'Are you going to run more time steps ? '//
     &             '(0=No, 1=yes)'
        write(*,*) stars
        read(*,*,iostat=ios) yesorno
        if (ios.ne.0) yesorno = 0
        if (yesorno.ne.0) goto 1
      endif

      call time_print
      call time_elapsed(s2)
      write(*,*)'        Elapsed CPU time = ', s2-s1
      call part_report
      end
