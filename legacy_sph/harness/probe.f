c-----------------------------------------------------------------------
      subroutine probe_forces(itimestep, dt, ntotal, nvirt, mass, x, vx,
     &           rho, p, niac, pair_i, pair_j, dwdx, indvxdt, exdvxdt,
     &           ardvxdt, av)
c-----------------------------------------------------------------------
c     A diagnostic of a blow-up (our addition, off unless param.inc's
c     probe_speed > 0): at every step, each real particle faster than
c     probe_speed times the speed guard's reference speed V (the lid's
c     in the cavity) has the parts of its velocity change over the step
c     written, one line, to probe.dat in the run folder.  single_step
c     calls it after the last force, with the velocities it evaluated
c     the forces at (the predicted ones of the leap-frog).  It only
c     reads, so a run with the probe writes the files of one without.
c
c     itimestep, dt, ntotal        step, time step, real particles  [in]
c     nvirt                        virtual particles                [in]
c     mass, x, vx, rho, p          the state the forces used        [in]
c     niac, pair_i, pair_j, dwdx   the pairs, grad W                [in]
c     indvxdt  internal force (pressure and viscous stress)         [in]
c     exdvxdt  external force (the walls' repulsion, gravity)       [in]
c     ardvxdt  artificial viscosity                                 [in]
c     av       XSPH correction, which the integrator adds to the
c              velocity itself                                      [in]
c
c     int_force sums pressure and viscous stress into one rate, so the
c     pressure part is summed again here with int_force's formula
c     (pa_sph) from the same p, rho and grad W, and the viscous part is
c     the rest.  The columns: step, particle, x, y, vx, vy, |v|/V, then
c     dt times the pressure, viscous, wall (external) and artificial
c     viscosity accelerations and the XSPH term, each as x, y: all in
c     m/s, the velocity each adds in the step, so that the XSPH term
c     compares with the forces.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itimestep, ntotal, nvirt, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision dt, mass(maxn), x(dim,maxn), vx(dim,maxn),
     &     rho(maxn), p(maxn), dwdx(dim,max_interaction),
     &     indvxdt(dim,maxn), exdvxdt(dim,maxn), ardvxdt(dim,maxn),
     &     av(dim,maxn)
      double precision e0, vref
      common /sphgrd/ e0, vref
      integer i, j, k, d, unit, nfast
      logical fast(maxn), opened
      double precision prdvxdt(dim,maxn), v2, h, vlim
      save fast, prdvxdt, unit, opened
      data opened /.false./

      if (.not.(probe_speed.gt.0.d0)) return
      if (.not.opened) then
        open(newunit=unit, file=trim(run_dir)//'/probe.dat',
     &       status='replace')
        write(unit,'(a)') '# step particle x y vx vy speed/V '//
     &    'dt*pressure(x y) dt*viscous(x y) dt*wall(x y) '//
     &    'dt*art_visc(x y) xsph(x y); velocities in m/s'
        opened = .true.
      endif
      vlim = probe_speed*vref
      nfast = 0
      do i = 1, ntotal
        v2 = 0.d0
        do d = 1, dim
          v2 = v2 + vx(d,i)**2
        enddo
        fast(i) = v2.gt.vlim**2
        if (fast(i)) nfast = nfast + 1
      enddo
      if (nfast.eq.0) return
      do i = ntotal+1, ntotal+nvirt
        fast(i) = .false.
      enddo

      do i = 1, ntotal
        do d = 1, dim
          prdvxdt(d,i) = 0.d0
        enddo
      enddo
      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        if (fast(i) .or. fast(j)) then
          do d = 1, dim
            if (pa_sph.eq.1) then
              h = -(p(i) + p(j))*dwdx(d,k)/(rho(i)*rho(j))
            else
              h = -(p(i)/rho(i)**2 + p(j)/rho(j)**2)*dwdx(d,k)
            endif
            if (i.le.ntotal) prdvxdt(d,i) = prdvxdt(d,i) + mass(j)*h
            if (j.le.ntotal) prdvxdt(d,j) = prdvxdt(d,j) - mass(i)*h
          enddo
        endif
      enddo

      do i = 1, ntotal
        if (fast(i)) then
          v2 = 0.d0
          do d = 1, dim
            v2 = v2 + vx(d,i)**2
          enddo
          write(unit,'(i8,1x,i8,5(1x,es12.5),10(1x,es11.3))')
     &      itimestep, i, (x(d,i), d = 1, dim), (vx(d,i), d = 1, dim),
     &      sqrt(v2)/vref,
     &      (dt*prdvxdt(d,i), d = 1, dim),
     &      (dt*(indvxdt(d,i) - prdvxdt(d,i)), d = 1, dim),
     &      (dt*exdvxdt(d,i), d = 1, dim),
     &      (dt*ardvxdt(d,i), d = 1, dim),
     &      (av(d,i), d = 1, dim)
        endif
      enddo
      flush(unit)
      end
