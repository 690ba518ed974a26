c-----------------------------------------------------------------------
      subroutine single_step(itimestep, dt, ntotal, hsml, mass, x, vx,
     &           u, s, rho, p, t, tdsdt, dx, dvx, du, ds, drho, itype,
     &           av)
c-----------------------------------------------------------------------
c     One evaluation of the right-hand sides, as src/single_step.f,
c     over MPI ranks.  Arguments as there; ntotal is the number of real
c     particles over all ranks, and this rank's particles are those of
c     dist.inc: its real particles, its virtual ones, then the ghosts.
c
c     What differs from src/single_step.f, and why:
c     - The virtual particles are set at the start of the step
c       (dist_step_begin), before the predictor, which does not touch
c       them.
c     - The search is bgrid_mpi's: the halo (ghosts: the other ranks'
c       particles within reach of this rank's) and the pairs of this
c       rank's particles over them, in the one-process order of the
c       global ids, with direct_find's w and dwdx.  A particle's sums
c       over the pairs therefore add the same terms in the same order
c       as in one process.  The pair loops still add into the ghost
c       slots too; those sums are partial, never read, and replaced
c       by the owners' values where a later loop reads them.
c     - Ghost updates where a routine reads a neighbour's state: the
c       mass, velocity, internal energy, density and type of the
c       ghosts before the density (vx and u after the predictor), the
c       density after it, and inside int_force the shear tensor
c       (dist_tensor).  The ghosts' viscosity, pressure and sound
c       speed are computed from these copies by the book's own
c       per-particle loops, which run over the ghosts as well
c       (viscosity, int_force): the same inputs give the owners' bits.
c     - The per-particle loops of this routine run over this rank's
c       real particles, the routines of the pairs over its particles
c       (and ghosts, as said); h_upgrade and av_vel over its real ones,
c       as they run over ntotal in one process.
c     - Only rank 0 prints (no statistics of the monitored particle,
c       which lives on one rank).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'timers.inc'
      include 'dist.inc'
      integer itimestep, ntotal, itype(maxn)
      double precision dt, hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), u(maxn), s(maxn), rho(maxn), p(maxn),
     &     t(maxn), tdsdt(maxn), dx(dim,maxn), dvx(dim,maxn),
     &     du(maxn), ds(maxn), drho(maxn), av(dim, maxn)
      integer i, d, nl, nall, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), ns(maxn)
      double precision w(max_interaction), dwdx(dim,max_interaction),
     &     indvxdt(dim,maxn), exdvxdt(dim,maxn), ardvxdt(dim,maxn),
     &     avdudt(maxn), ahdudt(maxn), c(maxn), eta(maxn)
      save pair_i, pair_j, ns, w, dwdx, indvxdt, exdvxdt, ardvxdt,
     &     avdudt, ahdudt, c, eta

      do i = 1, dist_nlr
        avdudt(i) = 0.
        ahdudt(i) = 0.
        do d = 1, dim
          indvxdt(d,i) = 0.
          ardvxdt(d,i) = 0.
          exdvxdt(d,i) = 0.
        enddo
      enddo
      call run_note_virt(dist_nvirt)

c     Ghosts, the pairs and the kernel values:

      call part_to(t_search)
      call dist_halo(x, hsml)
      nl = dist_nl
      nall = dist_nl + dist_ng
      call dist_find(x, hsml, niac, pair_i, pair_j, w, dwdx, ns)
      call dist_ghosts_state(mass, vx, u, rho)
      call dist_ghosts_int(1, itype)

c     Density approximation or change rate:

      call part_to(t_density)
      if (summation_density) then
        call sum_density(nl, hsml, mass, niac, pair_i, pair_j, w,
     &       itype, rho)
        call dist_ghosts_double(1, rho)
      else
        call con_density(nl, mass, niac, pair_i, pair_j, dwdx, vx,
     &       itype, x, rho, drho)
      endif

c     Dynamic viscosity:

      if (visc) then
        call part_to(t_visc)
        call viscosity(nall, itype, x, rho, eta)
      endif

c     Internal forces:

      call part_to(t_intforce)
      call int_force(itimestep, dt, nall, hsml, mass, vx, niac,
     &     rho, eta, pair_i, pair_j, dwdx, u, itype, x, t, c, p,
     &     indvxdt, tdsdt, du)

c     Artificial viscosity:

      if (visc_artificial) then
        call part_to(t_artvisc)
        call art_visc(nl, hsml, mass, x, vx, niac, rho, c,
     &       pair_i, pair_j, w, dwdx, ardvxdt, avdudt)
      endif

c     External forces:

      if (ex_force) then
        call part_to(t_exforce)
        call ext_force(nl, mass, x, niac, pair_i, pair_j,
     &       itype, hsml, exdvxdt)
      endif

c     Evolution of the smoothing length (artificial heat is refused by
c     dist_begin):

      if (sle.ne.0) then
        call part_to(t_hsml)
        call h_upgrade(dt, dist_nlr, mass, vx, rho, niac, pair_i,
     &       pair_j, dwdx, hsml)
      endif

c     Average velocity (XSPH) of each particle, for the drift:

      if (average_velocity) then
        call part_to(t_avvel)
        call av_vel(dist_nlr, mass, niac, pair_i, pair_j, w, vx, rho,
     &       av)
      endif
      call part_end

c     Convert the rates to the velocity and energy equations:

      do i = 1, dist_nlr
        do d = 1, dim
          dvx(d,i) = indvxdt(d,i) + exdvxdt(d,i) + ardvxdt(d,i)
        enddo
        du(i) = du(i) + avdudt(i) + ahdudt(i)
      enddo
      end
