c-----------------------------------------------------------------------
      subroutine single_step(itimestep, dt, ntotal, hsml, mass, x, vx,
     &           u, s, rho, p, t, tdsdt, dx, dvx, du, ds, drho, itype,
     &           av)
c-----------------------------------------------------------------------
c     One evaluation of the right-hand sides: virtual particles, pair
c     search, density, and the forces.  Only the effects that param.inc
c     switches on are evaluated (each call below sits under its switch),
c     and each part is timed: part_to (our harness) stops the part that
c     runs and starts the next one, part_end stops the last one.
c
c     itimestep current time step number                          [in]
c     dt        time step                                         [in]
c     ntotal    number of real particles                          [in]
c     hsml      smoothing lengths                             [in/out]
c     mass      particle masses                               [in/out]
c     x         particle positions                            [in/out]
c     vx        particle velocities                           [in/out]
c     u         particle internal energy                      [in/out]
c     s         particle entropy (not used)                       [in]
c     rho       density                                       [in/out]
c     p         pressure                                         [out]
c     t         temperature (not used)                        [in/out]
c     tdsdt     production of viscous entropy                    [out]
c     dx        dx = vx = dx/dt (not used)                       [out]
c     dvx       dvx = dvx/dt, force per unit mass                [out]
c     du        du  = du/dt                                      [out]
c     ds        ds  = ds/dt (not used)                           [out]
c     drho      drho = drho/dt                                   [out]
c     itype     type of particle                              [in/out]
c     av        XSPH correction of the velocity                  [out]
c
c     Virtual particles are appended after the real ones, and the
c     routines see ntotal+nvirt particles, except h_upgrade and av_vel
c     (ntotal).  The large work arrays are SAVEd (static).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'timers.inc'
      integer itimestep, ntotal, itype(maxn)
      double precision dt, hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), u(maxn), s(maxn), rho(maxn), p(maxn),
     &     t(maxn), tdsdt(maxn), dx(dim,maxn), dvx(dim,maxn),
     &     du(maxn), ds(maxn), drho(maxn), av(dim, maxn)
      integer i, d, nvirt, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), ns(maxn)
      double precision w(max_interaction), dwdx(dim,max_interaction),
     &     indvxdt(dim,maxn), exdvxdt(dim,maxn), ardvxdt(dim,maxn),
     &     avdudt(maxn), ahdudt(maxn), c(maxn), eta(maxn)
      save pair_i, pair_j, ns, w, dwdx, indvxdt, exdvxdt, ardvxdt,
     &     avdudt, ahdudt, c, eta

      do i = 1, ntotal
        avdudt(i) = 0.
        ahdudt(i) = 0.
        do d = 1, dim
          indvxdt(d,i) = 0.
          ardvxdt(d,i) = 0.
          exdvxdt(d,i) = 0.
        enddo
      enddo

c     Positions of the virtual particles:

      nvirt = 0
      if (virtual_part) then
        call part_to(t_virtual)
        call virt_part(itimestep, ntotal, nvirt, hsml, mass, x, vx,
     &       rho, u, p, itype)
      endif
      call run_note_virt(nvirt)

c     Interaction parameters, the pairs and the kernel values:

      call part_to(t_search)
      if (nnps.eq.1) then
        call direct_find(itimestep, ntotal+nvirt, hsml, x, niac,
     &       pair_i, pair_j, w, dwdx, ns)
      else if (nnps.eq.2) then
        call link_list(itimestep, ntotal+nvirt, hsml(1), x, niac,
     &       pair_i, pair_j, w, dwdx, ns)
      else
c       The original called tree_search here, which it never shipped.
        call run_fail('nnps = 3: tree_search is not part of this code')
      endif

c     Density approximation or change rate:

      call part_to(t_density)
      call wall_slip(ntotal, nvirt, x, vx, niac, pair_i, pair_j, w)
      if (summation_density) then
        call sum_density(ntotal+nvirt, hsml, mass, niac, pair_i,
     &       pair_j, w, itype, rho)
      else
        call con_density(ntotal+nvirt, mass, niac, pair_i, pair_j,
     &       dwdx, vx, itype, x, rho, drho)
      endif

c     Dynamic viscosity:

      if (visc) then
        call part_to(t_visc)
        call viscosity(ntotal+nvirt, itype, x, rho, eta)
      endif

c     Internal forces:

      call part_to(t_intforce)
      call int_force(itimestep, dt, ntotal+nvirt, hsml, mass, vx, niac,
     &     rho, eta, pair_i, pair_j, dwdx, u, itype, x, t, c, p,
     &     indvxdt, tdsdt, du)

c     Artificial viscosity:

      if (visc_artificial) then
        call part_to(t_artvisc)
        call art_visc(ntotal+nvirt, hsml, mass, x, vx, niac, rho, c,
     &       pair_i, pair_j, w, dwdx, ardvxdt, avdudt)
      endif

c     External forces:

      if (ex_force) then
        call part_to(t_exforce)
        call ext_force(ntotal+nvirt, mass, x, niac, pair_i, pair_j,
     &       itype, hsml, exdvxdt)
      endif

c     Evolution of the smoothing length, then the artificial heat
c     (which therefore sees the new h, as in the original):

      if (sle.ne.0) then
        call part_to(t_hsml)
        call h_upgrade(dt, ntotal, mass, vx, rho, niac, pair_i,
     &       pair_j, dwdx, hsml)
      endif

      if (heat_artificial) then
        call part_to(t_artheat)
        call art_heat(ntotal+nvirt, hsml, mass, x, vx, niac, rho, u,
     &       c, pair_i, pair_j, w, dwdx, ahdudt)
      endif

c     Average velocity (XSPH) of each particle, for the drift:

      if (average_velocity) then
        call part_to(t_avvel)
        call av_vel(ntotal, mass, niac, pair_i, pair_j, w, vx, rho, av)
      endif
      call part_end
      if (probe_speed.gt.0.d0) call probe_forces(itimestep, dt, ntotal,
     &     nvirt, mass, x, vx, rho, p, niac, pair_i, pair_j, dwdx,
     &     indvxdt, exdvxdt, ardvxdt, av)

c     Convert the rates to the velocity and energy equations:

      do i = 1, ntotal
        do d = 1, dim
          dvx(d,i) = indvxdt(d,i) + exdvxdt(d,i) + ardvxdt(d,i)
        enddo
        du(i) = du(i) + avdudt(i) + ahdudt(i)
      enddo

      if (mod(itimestep,run_pstep).eq.0) then
        write(*,*)
        write(*,*) '**** Information for particle ****', moni_particle
        write(*,101)'internal a ','artifical a=',
     &              'external a ','total a '
        write(*,100) indvxdt(1,moni_particle), ardvxdt(1,moni_particle),
     &               exdvxdt(1,moni_particle), dvx(1,moni_particle)
      endif
101   format(1x,4(2x,a12))
100   format(1x,4(2x,e12.6))

      end
