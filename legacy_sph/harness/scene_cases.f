c-----------------------------------------------------------------------
c     Initial states of the hard-case scenes (our addition): the scene's
c     param.inc selects one with scene_case, and shock_tube or
c     shear_cavity (input.f) calls these after making the book's set-up.
c
c     tube_case    1 strong shock tube, 2 Toro's "123" problem,
c                  3 doubled particles, 4 particles far outside
c     cavity_case  3 doubled particles, 4 particles far outside
c
c     Doubled particles: a chosen particle gives half its mass to a copy
c     appended after the others, at the same place or nearly (1e-8 h
c     away).  Far particles are appended with the state of the last one.
c     Both keep the book's particles 1..n and their order, so that the
c     book's pairs come in the same order and the book run is an oracle:
c     with far particles the book's particles move bit for bit as in the
c     book; with doubled ones they agree with the book to round-off
c     (half masses at one place add up to the whole).
c-----------------------------------------------------------------------
      subroutine tube_case(x, vx, mass, rho, p, u, itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     Arguments as for input; ntotal in and out.
c
c     1: the book's tube and left state; right rho = 0.25, p = 1e-4
c        (u = 1e-3), so p_L/p_R = 1e4.
c     2: "123" (Toro, test 2): rho = 1, p = 0.4 (u = 1), v = -2 for
c        x < 0 and +2 for x > 0, n particles evenly on [-0.6, 0.6]
c        (spacing 1.2/n, h twice the spacing): two rarefactions leave a
c        near vacuum in the middle.
c     3, 4: see above.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer ndup, nfar
      parameter (ndup = 8, nfar = 5)
      integer i, k, dup(ndup), near(ndup)
      double precision dx, far(nfar), pos(3)
c     Doubled: the free ends, particles deep in each side, the three
c     around the membrane; near(k) = 1 for a copy 1e-8 h away.
      data dup /1, 100, 200, 319, 320, 321, 360, 400/
      data near /0, 0, 1, 0, 1, 0, 1, 0/
c     Far: a million and a thousand tube lengths away, and one pair
c     close enough to interact with each other.
      data far /-1.d6, -1.d3, 1.d3, 1.00001d3, 1.d6/

      do k = 1, 3
        pos(k) = 0.d0
      enddo

      if (scene_case.eq.1) then
        do i = 1, ntotal
          if (x(1,i).gt.1.e-8) then
            rho(i) = 0.25d0
            u(i) = 1.d-3
            p(i) = 1.d-4
          endif
        enddo

      else if (scene_case.eq.2) then
        dx = 1.2d0/dble(ntotal)
        do i = 1, ntotal
          x(1,i) = -0.6d0 + (dble(i) - 0.5d0)*dx
          mass(i) = dx
          hsml(i) = 2.d0*dx
          rho(i) = 1.d0
          p(i) = 0.4d0
          u(i) = 1.d0
          if (x(1,i).lt.0.d0) then
            vx(1,i) = -2.d0
          else
            vx(1,i) = 2.d0
          endif
        enddo

      else if (scene_case.eq.3) then
        if (run_n.ne.400) call run_fail('scene_case 3 needs n = 400')
        if (ntotal + ndup.gt.maxn) call run_fail('scene_case 3: '//
     &                                'particles over maxn')
        do k = 1, ndup
          pos(1) = x(1,dup(k)) + near(k)*1.d-8*hsml(dup(k))
          call case_copy(dup(k), ntotal + k, pos, x, vx, mass, rho, p,
     &                   u, itype, hsml)
          mass(dup(k)) = 0.5d0*mass(dup(k))
          mass(ntotal + k) = mass(dup(k))
        enddo
        ntotal = ntotal + ndup

      else if (scene_case.eq.4) then
        if (ntotal + nfar.gt.maxn) call run_fail('scene_case 4: '//
     &                                'particles over maxn')
        do k = 1, nfar
          pos(1) = far(k)
          call case_copy(ntotal, ntotal + k, pos, x, vx, mass, rho, p,
     &                   u, itype, hsml)
        enddo
        ntotal = ntotal + nfar

      else
        call run_fail('scene_case: no such case for the shock tube')
      endif
      end

c-----------------------------------------------------------------------
      subroutine cavity_case(x, vx, mass, rho, p, u, itype, hsml,
     &           ntotal)
c-----------------------------------------------------------------------
c     Arguments as for input; ntotal in and out.  3 and 4 as above, for
c     the book cavity (n = 40): doubled, a corner particle, the
c     monitored one under the lid by the right wall, and particles by
c     the walls and inside; far, four particles well away from the box
c     and one pair just outside it, 2 mm from the walls, that interact.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer ndup, nfar
      parameter (ndup = 6, nfar = 6)
      integer k, d, dup(ndup), near(ndup)
      double precision farx(nfar), fary(nfar), pos(3)
      data dup /1, 20, 820, 821, 1234, 1600/
      data near /0, 1, 0, 1, 0, 1/
      data farx /1.d6, -1.d3, 5.d-4, 1.d3, -2.d-3, -1.9875d-3/
      data fary /1.d6, 5.d-4, -1.d3, 1.d3, -2.d-3, -2.d-3/

      do k = 1, 3
        pos(k) = 0.d0
      enddo

      if (run_n.ne.40) call run_fail('cavity_case needs n = 40')
      if (scene_case.eq.3) then
        if (ntotal + ndup + 8*run_n.gt.maxn)
     &    call run_fail('scene_case 3: particles over maxn')
        do k = 1, ndup
          do d = 1, dim
            pos(d) = x(d,dup(k)) + near(k)*1.d-8*hsml(dup(k))
          enddo
          call case_copy(dup(k), ntotal + k, pos, x, vx, mass, rho, p,
     &                   u, itype, hsml)
          mass(dup(k)) = 0.5d0*mass(dup(k))
          mass(ntotal + k) = mass(dup(k))
        enddo
        ntotal = ntotal + ndup

      else if (scene_case.eq.4) then
        if (ntotal + nfar + 8*run_n.gt.maxn)
     &    call run_fail('scene_case 4: particles over maxn')
        do k = 1, nfar
          pos(1) = farx(k)
          pos(2) = fary(k)
          call case_copy(ntotal, ntotal + k, pos, x, vx, mass, rho, p,
     &                   u, itype, hsml)
        enddo
        ntotal = ntotal + nfar

      else
        call run_fail('scene_case: no such case for the cavity')
      endif
      end

c-----------------------------------------------------------------------
      subroutine case_copy(i, j, pos, x, vx, mass, rho, p, u, itype,
     &           hsml)
c-----------------------------------------------------------------------
c     Make particle j a copy of particle i (its mass too) at pos.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer i, j, itype(maxn)
      double precision pos(3), x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer d

      do d = 1, dim
        x(d,j) = pos(d)
        vx(d,j) = vx(d,i)
      enddo
      mass(j) = mass(i)
      rho(j) = rho(i)
      p(j) = p(i)
      u(j) = u(i)
      itype(j) = itype(i)
      hsml(j) = hsml(i)
      end
