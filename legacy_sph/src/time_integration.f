c-----------------------------------------------------------------------
      subroutine time_integration(x, vx, mass, rho, p, u, c, s, e,
     &           itype, hsml, ntotal, maxtimestep, dt)
c-----------------------------------------------------------------------
c     Leap-frog time integration (Liu & Liu).  After step n, x holds x^n
c     and vx, u (and rho with the continuity equation) the half-step
c     values.  Step 1 is a half kick from the initial state; every later
c     step predicts the integer level with the previous rates, evaluates
c     the rates, and kicks from the half level.
c
c     x           coordinates of particles                   [in/out]
c     vx          velocities of particles                    [in/out]
c     mass        mass of particles                              [in]
c     rho         densities of particles                     [in/out]
c     p           pressure of particles                      [in/out]
c     u           internal energy of particles               [in/out]
c     c           sound velocity of particles (passed on)       [out]
c     s           entropy of particles (not used)               [out]
c     e           total energy of particles (not used)          [out]
c     itype       types of particles                             [in]
c     hsml        smoothing lengths of particles             [in/out]
c     ntotal      total particle number                          [in]
c     maxtimestep number of steps of this call                   [in]
c     dt          time step                                      [in]
c
c     The step counter, the clock and the rates du, drho, dvx survive
c     between calls (SAVE, zero at load), so that a second call goes on
c     where the first stopped: the numbering, the time and the predictor
c     continue, as the original did on compilers with static locals.
c     The print and save cadence is the run's (run.inc).  After every
c     step, step_done (our harness) notes the step and the time for the
c     writers and the stability guard checks the new state, before a
c     save can write it; it only reads the state.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'timers.inc'
      integer itype(maxn), ntotal, maxtimestep
      double precision x(dim, maxn), vx(dim, maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), s(maxn), e(maxn),
     &     hsml(maxn), dt
      integer i, itimestep, d, current_ts, nstart
      double precision v_min(dim, maxn), u_min(maxn), rho_min(maxn),
     &     dx(dim,maxn), dvx(dim, maxn), du(maxn), drho(maxn),
     &     av(dim, maxn), ds(maxn), t(maxn), tdsdt(maxn)
      double precision time, temp_rho, temp_u
      integer dvxlen
      parameter (dvxlen = dim*maxn)
      save v_min, u_min, rho_min, dx, dvx, du, drho, av, ds, t, tdsdt
      save current_ts, nstart, time
      data current_ts, nstart /0, 0/
      data time /0.d0/
      data du, drho /maxn*0.d0, maxn*0.d0/
      data dvx /dvxlen*0.d0/

      call part_start(t_total)

      do i = 1, ntotal
        do d = 1, dim
          av(d, i) = 0.
        enddo
      enddo

c     The stability guard (our addition) keeps the initial energy.
      if (nstart.eq.0) call guard_start(ntotal, vx, mass, u)

      do itimestep = nstart+1, nstart+maxtimestep

        current_ts = current_ts+1
        if (mod(itimestep,run_pstep).eq.0) then
          write(*,*)'______________________________________________'
          write(*,*)'  current number of time step =',
     &              itimestep,'     current time=', real(time+dt)
          write(*,*)'______________________________________________'
        endif

c       If not the first time step, then update thermal energy,
c       density and velocity half a time step (predictor)

        if (itimestep .ne. 1) then

          do i = 1, ntotal
            u_min(i) = u(i)
            temp_u = 0.
            if (dim.eq.1) temp_u = -nsym*p(i)*vx(1,i)/x(1,i)/rho(i)
            u(i) = u(i) + (dt/2.)* (du(i)+temp_u)
            if (u(i).lt.0) u(i) = 0.

            if (.not.summation_density) then
              rho_min(i) = rho(i)
              temp_rho = 0.
              if (dim.eq.1) temp_rho = -nsym*rho(i)*vx(1,i)/x(1,i)
              rho(i) = rho(i) + (dt/2.)*(drho(i) + temp_rho)
            endif

            do d = 1, dim
              v_min(d, i) = vx(d, i)
              vx(d, i) = vx(d, i) + (dt/2.)*dvx(d, i)
            enddo
          enddo

        endif

c       Definition of variables out of the function vector:

        call single_step(itimestep, dt, ntotal, hsml, mass, x, vx, u,
     &       s, rho, p, t, tdsdt, dx, dvx, du, ds, drho, itype, av)

        if (itimestep .eq. 1) then

          do i = 1, ntotal
            temp_u = 0.
            if (dim.eq.1) temp_u = -nsym*p(i)*vx(1,i)/x(1,i)/rho(i)
            u(i) = u(i) + (dt/2.)*(du(i) + temp_u)
            if (u(i).lt.0) u(i) = 0.

            if (.not.summation_density) then
              temp_rho = 0.
              if (dim.eq.1) temp_rho = -nsym*rho(i)*vx(1,i)/x(1,i)
              rho(i) = rho(i) + (dt/2.)* (drho(i)+ temp_rho)
            endif

            do d = 1, dim
              vx(d, i) = vx(d, i) + (dt/2.) * dvx(d, i) + av(d, i)
              x(d, i) = x(d, i) + dt * vx(d, i)
            enddo
          enddo

        else

          do i = 1, ntotal
            temp_u = 0.
            if (dim.eq.1) temp_u = -nsym*p(i)*vx(1,i)/x(1,i)/rho(i)
            u(i) = u_min(i) + dt*(du(i)+temp_u)
            if (u(i).lt.0) u(i) = 0.

            if (.not.summation_density) then
              temp_rho = 0.
              if (dim.eq.1) temp_rho = -nsym*rho(i)*vx(1,i)/x(1,i)
              rho(i) = rho_min(i) + dt*(drho(i)+temp_rho)
            endif

            do d = 1, dim
              vx(d, i) = v_min(d, i) + dt * dvx(d, i) + av(d, i)
              x(d, i) = x(d, i) + dt * vx(d, i)
            enddo
          enddo

        endif

        time = time + dt
        call step_done(itimestep, time, ntotal, x, vx, mass, rho, p, u)

        if (mod(itimestep,run_sstep).eq.0) then
          call output(x, vx, mass, rho, p, u, c, itype, hsml, ntotal)
        endif

        if (mod(itimestep,run_pstep).eq.0) then
          write(*,*)
          write(*,101)'x','velocity', 'dvx'
          write(*,100)x(1,moni_particle), vx(1,moni_particle),
     &                dvx(1,moni_particle)
        endif

101     format(1x,3(2x,a12))
100     format(1x,3(2x,e12.6))

      enddo

      nstart = current_ts

      call part_stop(t_total)
      end
