c-----------------------------------------------------------------------
      subroutine virt_part(itimestep, ntotal, nvirt, hsml, mass, x, vx,
     &           rho, u, p, itype)
c-----------------------------------------------------------------------
c     Virtual (boundary) particles of the Monaghan type, appended after
c     the ntotal real particles and set anew at every step, so that the
c     walls never move.
c
c     itimestep current time step number                          [in]
c     ntotal    number of real particles                          [in]
c     nvirt     number of virtual particles                      [out]
c     hsml      smoothing lengths                             [in/out]
c     mass      particle masses                               [in/out]
c     x         coordinates of all particles                  [in/out]
c     vx        velocities of all particles                   [in/out]
c     rho       density                                       [in/out]
c     u         internal energy                               [in/out]
c     p         pressure                                      [in/out]
c     itype     type of particles                             [in/out]
c
c     Generated walls (hard-wired to the cavity of shear_cavity, whose
c     size n per side they follow): the lid y = xl moving at v_inf, the
c     bottom y = 0, then the left x = 0 and right x = xl walls, each one
c     row spaced dx/2, the corners owned by the lid and the bottom row:
c     2*(2n+1) + 2*(2n-1) = 8n particles.  Their mass is rho*dx**2 like
c     a real particle's although they are spaced dx/2 (kept from the
c     original, see legacy_sph/README.md).  cavity_size gives the size,
c     as to shear_cavity.  The files live in the run directory
c     (run_open3), and the run's print and save intervals (run.inc)
c     apply.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itimestep, ntotal, nvirt, itype(maxn)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), u(maxn), p(maxn)
      integer i, j, d, im, mp
      double precision xl, dx, v_inf, pos(2), vel(2)

      if (vp_input) then

        call run_open3('', '_vp', 'old')
        read(1,*) nvirt
        if (ntotal+nvirt.gt.maxn) call run_fail('xv_vp.dat: real and '
     &                        //'virtual particles exceed maxn')
        do j = 1, nvirt
          i = ntotal + j
          read(1,*) im, (x(d, i),d = 1, dim), (vx(d, i),d = 1, dim)
          read(2,*) im, mass(i), rho(i), p(i), u(i)
          read(3,*) im, itype(i), hsml(i)
        enddo
        close(1)
        close(2)
        close(3)

      else

c       pos and vel carry the two components, so that no constant
c       index 2 appears for the 1-D builds that compile this too.
        if (dim.ne.2) call run_fail('virtual particles are generated '//
     &                              'for dim = 2')
        nvirt = 0
        call cavity_size(mp, xl)
        dx = xl/mp
        v_inf = 1.e-3

c       Monaghan type virtual particle on the upper side

        do i = 1, 2*mp+1
          nvirt = nvirt + 1
          pos(1) = (i-1)*dx/2
          pos(2) = xl
          vel(1) = v_inf
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo

c       Monaghan type virtual particle on the lower side

        do i = 1, 2*mp+1
          nvirt = nvirt + 1
          pos(1) = (i-1)*dx/2
          pos(2) = 0.
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo

c       Monaghan type virtual particle on the left side

        do i = 1, 2*mp-1
          nvirt = nvirt + 1
          pos(1) = 0.
          pos(2) = i*dx/2
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo

c       Monaghan type virtual particle on the right side

        do i = 1, 2*mp-1
          nvirt = nvirt + 1
          pos(1) = xl
          pos(2) = i*dx/2
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo

        do i = 1, nvirt
          rho(ntotal + i) = 1000.
          mass(ntotal + i) = rho(ntotal + i) * dx * dx
          p(ntotal + i) = 0.
          u(ntotal + i) = 357.1
          itype(ntotal + i) = -2
          hsml(ntotal + i) = dx
        enddo
        call virt_rows(ntotal, nvirt, hsml, mass, x, vx, rho, u, p,
     &       itype)

      endif

      if (mod(itimestep,run_sstep).eq.0) then
        call run_open3('', '_vp', 'replace')
        write(1,*) nvirt
        do i = ntotal + 1, ntotal + nvirt
          write(1,1001) i, (x(d, i), d=1,dim), (vx(d, i), d = 1, dim)
          write(2,1002) i, mass(i), rho(i), p(i), u(i)
          write(3,1003) i, itype(i), hsml(i)
        enddo
1001    format(1x, I6, 6(2x, e14.8))
1002    format(1x, I6, 7(2x, e14.8))
1003    format(1x, I6, 2x, I4, 2x, e14.8)
        close(1)
        close(2)
        close(3)
      endif

      if (mod(itimestep,run_pstep).eq.0) then
        if (int_stat) then
          print *,' >> Statistics: Virtual boundary particles:'
          print *,'          Number of virtual particles:',nvirt
        endif
      endif
      end

c-----------------------------------------------------------------------
      subroutine virt_put(i, pos, vel, x, vx)
c-----------------------------------------------------------------------
c     Store position pos and velocity vel of particle i.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer i
      double precision pos(2), vel(2), x(dim,maxn), vx(dim,maxn)
      integer d

      do d = 1, dim
        x(d, i) = pos(d)
        vx(d, i) = vel(d)
      enddo
      end
