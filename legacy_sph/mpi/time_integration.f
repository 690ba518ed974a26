c-----------------------------------------------------------------------
      subroutine time_integration(x, vx, mass, rho, p, u, c, s, e,
     &           itype, hsml, ntotal, maxtimestep, dt)
c-----------------------------------------------------------------------
c     The leap-frog loop of src/time_integration.f over MPI ranks.
c     Arguments as there; ntotal is the number of real particles over
c     all ranks, and each rank advances its own (dist_nlr, dist.inc).
c
c     What differs from src/time_integration.f, and why:
c     - Each step starts with dist_step_begin: the virtual particles
c       of the step (virt_part, moved here from single_step, which
c       changes nothing: it writes only the virtual particles, the
c       predictor only the real ones), and every dist_every steps a
c       partition that moves each particle, with every field that
c       lives from step to step (here the rates du, drho, dvx), to the
c       rank that owns its part of space.
c     - The loops over particles run over this rank's real particles.
c     - step_done and the saves see the state of all particles,
c       gathered on rank 0 (dist_state, dist_output), so that the
c       guard checks and the files are the one-process ones.
c     The arithmetic of each particle is the book's, unchanged, so its
c     bits are the one-process bits.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'timers.inc'
      include 'dist.inc'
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
      data av /dvxlen*0.d0/

      call part_start(t_total)

c     The book zeroes av of its particles here; av of a real particle
c     is only ever read after av_vel has set it (or is 0 all along
c     without average_velocity), so the whole array starts at 0 and
c     need not move with the particles.

c     The stability guard (our addition) keeps the initial energy; rank
c     0 holds every particle before the first step.
      if (nstart.eq.0 .and. dist_rank.eq.0) then
        call guard_start(ntotal, vx, mass, u)
      endif

      do itimestep = nstart+1, nstart+maxtimestep

        current_ts = current_ts+1
        if (mod(itimestep,run_pstep).eq.0 .and. dist_rank.eq.0) then
          write(*,*)'______________________________________________'
          write(*,*)'  current number of time step =',
     &              itimestep,'     current time=', real(time+dt)
          write(*,*)'______________________________________________'
        endif

c       The virtual particles of the step; the partition when due.

        call dist_step_begin(itimestep, x, vx, mass, rho, p, u, itype,
     &       hsml, du, drho, dvx)

c       If not the first time step, then update thermal energy,
c       density and velocity half a time step (predictor)

        if (itimestep .ne. 1) then

          do i = 1, dist_nlr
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

          do i = 1, dist_nlr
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

          do i = 1, dist_nlr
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
        call dist_state(itimestep, time, x, vx, mass, rho, p, u, dvx)

        if (mod(itimestep,run_sstep).eq.0) then
          call dist_output(x, vx, mass, rho, p, u, c, itype, hsml)
        endif

      enddo

      nstart = current_ts

      call part_stop(t_total)
      end
