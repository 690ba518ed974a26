c-----------------------------------------------------------------------
      program conservation
c-----------------------------------------------------------------------
c     Conservation in the shock tube, checked in memory after every step
c     of the run of the namelist given as the argument.
c
c     - mass: the sum of the particle masses never changes (exactly);
c     - momentum: the tube has no walls and every pair force acts on
c       both partners with opposite signs, so sum m*v stays at round-off
c       (bound: 1e-13 times sum m*|v|, plus 1e-18 for the first steps);
c     - energy: sum m*(u + v**2/2) drifts only slightly over the book
c       run, because u and v are staggered half steps (bound: 1e-3
c       relative, about ten times the drift seen).
c     Exit status 1 when a bound is broken.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer ntotal, itype(maxn), step, i
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), s(maxn), e(maxn),
     &     hsml(maxn), dt, m0, mt, mom, amom, en0, en, worst, drift
      save x, vx, mass, rho, p, u, c, s, e, hsml, itype

      call run_config
      if (run_asksteps .or. dim.ne.1) then
        write(0,*) 'conservation: shock tube, namelist with steps'
        call exit(2)
      endif
      call part_init
      dt = run_dt
      call input(x, vx, mass, rho, p, u, itype, hsml, ntotal)
      m0 = 0.d0
      en0 = 0.d0
      do i = 1, ntotal
        m0 = m0 + mass(i)
        en0 = en0 + mass(i)*(u(i) + 0.5d0*vx(1,i)**2)
      enddo

      worst = 0.d0
      do step = 1, run_steps
        call time_integration(x, vx, mass, rho, p, u, c, s, e, itype,
     &       hsml, ntotal, 1, dt)
        mt = 0.d0
        mom = 0.d0
        amom = 0.d0
        do i = 1, ntotal
          mt = mt + mass(i)
          mom = mom + mass(i)*vx(1,i)
          amom = amom + mass(i)*abs(vx(1,i))
        enddo
        if (mt.ne.m0) then
          write(0,*) 'step', step, ': mass', mt, ' instead of', m0
          call exit(1)
        endif
        if (abs(mom).gt.1.d-13*amom + 1.d-18) then
          write(0,*) 'step', step, ': momentum', mom, ' against',
     &               ' sum m|v| =', amom
          call exit(1)
        endif
        if (amom.gt.0.d0) worst = max(worst, abs(mom)/amom)
      enddo

      en = 0.d0
      do i = 1, ntotal
        en = en + mass(i)*(u(i) + 0.5d0*vx(1,i)**2)
      enddo
      drift = abs(en - en0)/en0
      write(*,'(a,es10.3)') ' momentum/sum m|v| at most ', worst
      write(*,'(a,es10.3)') ' relative energy drift     ', drift
      if (drift.gt.1.d-3) then
        write(0,*) 'energy drift', drift, ' over 1e-3'
        call exit(1)
      endif
      end
