c-----------------------------------------------------------------------
c     The stability guard (our addition to the original code).
c
c     guard_start(ntotal, vx, mass, u)   keep the initial total energy
c     guard_check(itimestep, ntotal, x, vx, mass, rho, p, u)
c                                        check the state after a step
c     step_done(itimestep, time, ntotal, x, vx, mass, rho, p, u)
c                                        note the step (run.inc), then
c                                        guard_check
c
c     time_integration calls step_done after every step, before a save
c     can write the new state, so that a run that goes wrong stops with
c     one clear line (standard error, exit status 1) and never writes a
c     NaN or an Inf.  The guard only reads the state: a run it lets
c     through writes exactly what it wrote without it.
c
c     Always on: every x, v, rho, p, u of the real particles is finite,
c     rho > 0 and u >= 0.
c
c     With the namelist's guard = g > 0: the total energy
c     E = sum m*(u + |v|**2/2) of the real particles may not grow by
c     more than g*E0 (E0 at the start).  An explicit step above the stable
c     limit makes the energy of a short-wave mode grow geometrically,
c     long before its numbers overflow: in the book shock tube at
c     dt = 0.006, just above its limit of about 0.00595, E grows by 2 %
c     in 12 steps and by a factor 1e14 in 30, without a single NaN.  A
c     stable run keeps E within 1e-4 (the shock tube's leap-frog drift)
c     or gains it slowly from a driving wall (the cavity's lid, about
c     1e-8 of E per second), so g = 0.01 tells the two apart.
c
c     With the namelist's speed_guard = s > 0: no real particle may be
c     faster than s*V, V the reference speed: the largest speed of a
c     real particle at the start or of a virtual (wall) particle in any
c     step so far (the cavity's lid).  A blow-up that starts at a few
c     particles (a particle pushed through a wall) raises their speed
c     many steps before the total energy of all particles shows it,
c     and costs one pass over the velocities.  A run whose reference
c     speed is 0 (everything at rest, no moving wall) cannot use it
c     and stops with a message.
c-----------------------------------------------------------------------
      subroutine guard_start(ntotal, vx, mass, u)
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal
      double precision vx(dim,maxn), mass(maxn), u(maxn)
      double precision e0, vref
      common /sphgrd/ e0, vref
      double precision guard_energy, guard_vmax

      e0 = guard_energy(ntotal, vx, mass, u)
      vref = guard_vmax(1, ntotal, vx)
      end

c-----------------------------------------------------------------------
      subroutine step_done(itimestep, time, ntotal, x, vx, mass, rho, p,
     &           u)
c-----------------------------------------------------------------------
c     After step itimestep, at time: note the step and the time for the
c     writers (run_istep, run_time of run.inc), then check the new state
c     (guard_check) before anything can write it.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itimestep, ntotal
      double precision time, x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn)

      run_istep = itimestep
      run_time = time
      call guard_check(itimestep, ntotal, x, vx, mass, rho, p, u)
      end

c-----------------------------------------------------------------------
      subroutine guard_check(itimestep, ntotal, x, vx, mass, rho, p, u)
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itimestep, ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn)
      double precision e0, vref
      common /sphgrd/ e0, vref
      integer i, d, nwall
      double precision e, grow, guard_energy, guard_vmax
      logical bad
      character*300 msg

      do i = 1, ntotal
        do d = 1, dim
          if (bad(x(d,i))) call guard_fail(itimestep, i, 'position',
     &                                     x(d,i))
          if (bad(vx(d,i))) call guard_fail(itimestep, i, 'velocity',
     &                                      vx(d,i))
        enddo
        if (bad(rho(i)) .or. .not.(rho(i).gt.0.d0))
     &    call guard_fail(itimestep, i, 'density', rho(i))
        if (bad(p(i))) call guard_fail(itimestep, i, 'pressure', p(i))
        if (bad(u(i)) .or. .not.(u(i).ge.0.d0))
     &    call guard_fail(itimestep, i, 'internal energy', u(i))
      enddo

      if (run_guard.gt.0.d0) then
        e = guard_energy(ntotal, vx, mass, u)
        grow = e - e0
        if (grow.gt.run_guard*abs(e0)) then
          write(msg,'(a,i0,a,es9.3,a,es11.5,a,es11.5,a,f0.2,a,f0.2,
     &      a,es9.3,a)') 'stability guard: step ', itimestep,
     &      ' (t = ', run_time, '): the total energy ', e,
     &      ' has grown from ', e0, ' by ', 100.d0*grow/abs(e0),
     &      ' % (guard ', 100.d0*run_guard, ' %); the time step ',
     &      run_dt, ' is above the stable limit'
          call run_fail(msg)
        endif
      endif

      if (run_sguard.gt.0.d0) then
c       With wall_mirror the rows behind the book's 8n wall particles
c       move with the fluid's extrapolated profile, so a blow-up would
c       raise the reference speed with itself: the walls' own speeds
c       are those of the book's row (virt_part makes it first).
        nwall = run_nvirt
        if (wall_mirror) nwall = min(run_nvirt, 8*run_n)
        vref = max(vref, guard_vmax(ntotal+1, ntotal+nwall, vx))
        if (.not.(vref.gt.0.d0)) then
          call run_fail('speed guard: no reference speed (every '//
     &      'initial and wall speed is 0); run without speed_guard')
        endif
        call guard_speed(itimestep, ntotal, x, vx, mass, u,
     &                   run_sguard*vref, vref)
      endif
      end

c-----------------------------------------------------------------------
      subroutine guard_speed(itimestep, ntotal, x, vx, mass, u, vmax,
     &           vref)
c-----------------------------------------------------------------------
c     Stop the run at the first real particle faster than vmax: its
c     number, speed, the speed in units of vref, and its position.
c     The squared speeds are compared, so that no root is taken per
c     particle.  The message adds the relative growth of the total
c     energy, (E - E0)/E0, to compare with the energy guard.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itimestep, ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn), u(maxn),
     &     vmax, vref
      double precision e0, vref0
      common /sphgrd/ e0, vref0
      integer i, d
      double precision v2, speed, grow, guard_energy
      character*400 msg
      character*80 pos

      do i = 1, ntotal
        v2 = 0.d0
        do d = 1, dim
          v2 = v2 + vx(d,i)**2
        enddo
        if (v2.gt.vmax**2) then
          speed = sqrt(v2)
          grow = (guard_energy(ntotal, vx, mass, u) - e0)/abs(e0)
          write(pos,'(3(es11.4,:,", "))') (x(d,i), d = 1, dim)
          write(msg,'(a,i0,a,es9.3,a,i0,a,es10.3,a,f0.1,a,es9.3,
     &      a,f0.1,a,a,a,es9.2)') 'speed guard: step ', itimestep,
     &      ' (t = ', run_time, '): particle ', i, ' has the speed ',
     &      speed, ' = ', speed/vref, ' times the reference speed ',
     &      vref, ' (speed_guard ', run_sguard, ') at x = (',
     &      trim(pos), '); total energy growth ', grow
          call run_fail(msg)
        endif
      enddo
      end

c-----------------------------------------------------------------------
      double precision function guard_vmax(i1, i2, vx)
c-----------------------------------------------------------------------
c     Largest speed |v| of particles i1 to i2 (0 when i2 < i1).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer i1, i2
      double precision vx(dim,maxn)
      integer i, d
      double precision v2

      guard_vmax = 0.d0
      do i = i1, i2
        v2 = 0.d0
        do d = 1, dim
          v2 = v2 + vx(d,i)**2
        enddo
        guard_vmax = max(guard_vmax, sqrt(v2))
      enddo
      end

c-----------------------------------------------------------------------
      subroutine guard_fail(itimestep, i, what, value)
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      integer itimestep, i
      character*(*) what
      double precision value
      character*300 msg

      write(msg,'(a,i0,a,es10.3,a,i0,a,a,a,es10.3)')
     &  'stability guard: step ', itimestep, ' (t = ', run_time,
     &  '): particle ', i, ' has the ', what, ' ', value
      call run_fail(msg)
      end

c-----------------------------------------------------------------------
      logical function bad(a)
c-----------------------------------------------------------------------
c     .true. when a is NaN (the only value unequal to itself) or +-Inf.
c-----------------------------------------------------------------------
      implicit none
      double precision a

      bad = (a.ne.a) .or. (abs(a).gt.huge(a))
      end

c-----------------------------------------------------------------------
      double precision function guard_energy(ntotal, vx, mass, u)
c-----------------------------------------------------------------------
c     Total energy sum m*(u + |v|**2/2) of the real particles.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal
      double precision vx(dim,maxn), mass(maxn), u(maxn)
      integer i, d
      double precision v2

      guard_energy = 0.d0
      do i = 1, ntotal
        v2 = 0.d0
        do d = 1, dim
          v2 = v2 + vx(d,i)**2
        enddo
        guard_energy = guard_energy + mass(i)*(u(i) + 0.5d0*v2)
      enddo
      end
