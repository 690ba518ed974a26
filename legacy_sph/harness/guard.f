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
c-----------------------------------------------------------------------
      subroutine guard_start(ntotal, vx, mass, u)
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal
      double precision vx(dim,maxn), mass(maxn), u(maxn)
      double precision e0
      common /sphgrd/ e0
      double precision guard_energy

      e0 = guard_energy(ntotal, vx, mass, u)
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
      double precision e0
      common /sphgrd/ e0
      integer i, d
      double precision e, grow, guard_energy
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
