c-----------------------------------------------------------------------
c     The distributed run's steps around the book's routines: the
c     virtual particles and the partition at the start of a step, the
c     state of all particles on rank 0 after it, and the saves.  The
c     fields gathered on rank 0 (common /sphall/) are in global-id
c     order, the one-process order, so that rank 0 passes them to the
c     book's routines unchanged.
c-----------------------------------------------------------------------

c-----------------------------------------------------------------------
      subroutine dist_step_begin(itimestep, x, vx, mass, rho, p, u,
     &           itype, hsml, du, drho, dvx)
c-----------------------------------------------------------------------
c     The virtual particles of the step (dist_virt), then, at the
c     first step, when the virtual particles have just joined the set,
c     and every dist_every steps, a partition: each particle moves to
c     its rank with every field that lives from one step to the next.
c     The partition does not change any particle's arithmetic, since a
c     rank's halo always holds every particle within reach of its own,
c     wherever they are: the interval only changes the work.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'dist.inc'
      integer itimestep, itype(maxn)
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn), du(maxn),
     &     drho(maxn), dvx(dim,maxn)
      integer nnew
      logical joined, parted
      save parted
      data parted /.false./

      joined = .false.
      if (virtual_part) call dist_virt(itimestep, x, vx, mass, rho, p,
     &     u, itype, hsml, joined)

      if (.not.parted .or. joined .or.
     &    mod(itimestep-1, dist_every).eq.0) then
        call dist_partition(x, nnew)
        call dist_migrate_double(dim, x)
        call dist_migrate_double(dim, vx)
        call dist_migrate_double(1, mass)
        call dist_migrate_double(1, rho)
        call dist_migrate_double(1, p)
        call dist_migrate_double(1, u)
        call dist_migrate_double(1, hsml)
        call dist_migrate_int(1, itype)
        call dist_migrate_double(1, du)
        call dist_migrate_double(1, drho)
        call dist_migrate_double(dim, dvx)
        call dist_migrate_int(1, dist_gid)
        call dist_partition_done(nnew)
        if (.not.parted .and. dist_rank.eq.0) then
          write(*,'(1x,a,i0,a,i0,a,i0,a,i0,a)') 'bgrid_mpi: ',
     &      dist_nreal, ' real and ', dist_nvirt,
     &      ' virtual particles on ', dist_size,
     &      ' ranks, a partition every ', dist_every, ' steps'
        endif
        parted = .true.
      endif
      end

c-----------------------------------------------------------------------
      subroutine dist_virt(itimestep, x, vx, mass, rho, p, u, itype,
     &           hsml, joined)
c-----------------------------------------------------------------------
c     The book's virt_part, called on rank 0 alone (it writes the
c     xv_vp files at the saves) for all virtual particles, into its
c     own arrays; rank 0 sends them to every rank, and each rank sets
c     those it owns.  At the first call they join the set: rank 0 takes
c     them all, with the global ids after the real particles', which
c     are their one-process indices (joined is then .true.).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'dist.inc'
      integer itimestep, itype(maxn)
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      logical joined
      integer nw
      parameter (nw = 2*dim + 6)
      integer i, k, d, nv, ib(1), iv(maxn)
      double precision xv(dim,maxn), vxv(dim,maxn), mv(maxn),
     &     rhov(maxn), pv(maxn), uv(maxn), hv(maxn), buf(nw,maxn)
      save xv, vxv, mv, rhov, pv, uv, hv, iv, buf
      character*120 msg

      nv = 0
      if (dist_rank.eq.0) then
        call virt_part(itimestep, dist_nreal, nv, hv, mv, xv, vxv,
     &       rhov, uv, pv, iv)
        do k = 1, nv
          i = dist_nreal + k
          do d = 1, dim
            buf(d, k) = xv(d, i)
            buf(dim+d, k) = vxv(d, i)
          enddo
          buf(2*dim+1, k) = mv(i)
          buf(2*dim+2, k) = rhov(i)
          buf(2*dim+3, k) = pv(i)
          buf(2*dim+4, k) = uv(i)
          buf(2*dim+5, k) = hv(i)
          buf(2*dim+6, k) = iv(i)
        enddo
      endif
      ib(1) = nv
      call dist_bcast_int(1, ib)
      nv = ib(1)
      call dist_bcast_double(nw*nv, buf)

      if (.not.dist_vplaced) then
        dist_nvirt = nv
        if (dist_rank.eq.0) then
          do k = 1, nv
            dist_gid(dist_nl + k) = dist_nreal + k
          enddo
          dist_nl = dist_nl + nv
        endif
        dist_vplaced = .true.
        joined = .true.
      else if (nv.ne.dist_nvirt) then
        write(msg,'(a,i0,a,i0)') 'the number of virtual particles '//
     &    'changed from ', dist_nvirt, ' to ', nv
        call run_fail(msg)
      endif

      do i = dist_nlr + 1, dist_nl
        k = dist_gid(i) - dist_nreal
        do d = 1, dim
          x(d, i) = buf(d, k)
          vx(d, i) = buf(dim+d, k)
        enddo
        mass(i) = buf(2*dim+1, k)
        rho(i) = buf(2*dim+2, k)
        p(i) = buf(2*dim+3, k)
        u(i) = buf(2*dim+4, k)
        hsml(i) = buf(2*dim+5, k)
        itype(i) = nint(buf(2*dim+6, k))
      enddo
      end

c-----------------------------------------------------------------------
      subroutine dist_state(itimestep, time, x, vx, mass, rho, p, u,
     &           dvx)
c-----------------------------------------------------------------------
c     After a step: step_done (the step and time for the writers, the
c     stability guard) on rank 0 with the state of all particles, the
c     others noting the step and time; at the print steps rank 0
c     prints the monitored particle as src/time_integration.f does.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'dist.inc'
      integer itimestep
      double precision time, x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), dvx(dim,maxn)
      double precision xa(dim,maxn), vxa(dim,maxn), ma(maxn),
     &     rhoa(maxn), pa(maxn), ua(maxn), ca(maxn), ha(maxn),
     &     dvxa(dim,maxn)
      integer ita(maxn)
      common /sphall/ xa, vxa, ma, rhoa, pa, ua, ca, ha, dvxa, ita
      integer nw, i, d
      parameter (nw = 2*dim + 4)
      double precision buf(nw, maxn), bufa(nw, maxn)
      save buf, bufa

c     One gather of the six fields packed per particle, not six.
      do i = 1, dist_nl
        do d = 1, dim
          buf(d, i) = x(d, i)
          buf(dim+d, i) = vx(d, i)
        enddo
        buf(2*dim+1, i) = mass(i)
        buf(2*dim+2, i) = rho(i)
        buf(2*dim+3, i) = p(i)
        buf(2*dim+4, i) = u(i)
      enddo
      call dist_gather_double(nw, buf, bufa)
      if (dist_rank.eq.0) then
        do i = 1, dist_nreal + dist_nvirt
          do d = 1, dim
            xa(d, i) = bufa(d, i)
            vxa(d, i) = bufa(dim+d, i)
          enddo
          ma(i) = bufa(2*dim+1, i)
          rhoa(i) = bufa(2*dim+2, i)
          pa(i) = bufa(2*dim+3, i)
          ua(i) = bufa(2*dim+4, i)
        enddo
      endif
      if (dist_rank.eq.0) then
        call step_done(itimestep, time, dist_nreal, xa, vxa, ma, rhoa,
     &       pa, ua)
      else
        run_istep = itimestep
        run_time = time
      endif

      if (mod(itimestep,run_pstep).eq.0) then
c       dvx of the virtual particles is never set; the gathered copy
c       holds 0 for them, as the one-process array does.
        call dist_gather_double(dim, dvx, dvxa)
        if (dist_rank.eq.0) then
          write(*,*)
          write(*,101)'x','velocity', 'dvx'
          write(*,100)xa(1,moni_particle), vxa(1,moni_particle),
     &                dvxa(1,moni_particle)
        endif
      endif
101   format(1x,3(2x,a12))
100   format(1x,3(2x,e12.6))
      end

c-----------------------------------------------------------------------
      subroutine dist_output(x, vx, mass, rho, p, u, c, itype, hsml)
c-----------------------------------------------------------------------
c     A save: the fields of all particles gathered on rank 0, which
c     calls the book's output (and so out_extra) with them.  c is not
c     written by output, and not gathered.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'dist.inc'
      integer itype(maxn)
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), hsml(maxn)
      double precision xa(dim,maxn), vxa(dim,maxn), ma(maxn),
     &     rhoa(maxn), pa(maxn), ua(maxn), ca(maxn), ha(maxn),
     &     dvxa(dim,maxn)
      integer ita(maxn)
      common /sphall/ xa, vxa, ma, rhoa, pa, ua, ca, ha, dvxa, ita

      call dist_gather_double(dim, x, xa)
      call dist_gather_double(dim, vx, vxa)
      call dist_gather_double(1, mass, ma)
      call dist_gather_double(1, rho, rhoa)
      call dist_gather_double(1, p, pa)
      call dist_gather_double(1, u, ua)
      call dist_gather_int(1, itype, ita)
      call dist_gather_double(1, hsml, ha)
      if (dist_rank.eq.0) then
        call output(xa, vxa, ma, rhoa, pa, ua, ca, ita, ha, dist_nreal)
      endif
      end

c-----------------------------------------------------------------------
      subroutine dist_ghosts_state(mass, vx, u, rho)
c-----------------------------------------------------------------------
c     The ghosts' mass, velocity, internal energy and density from
c     their owners, in one exchange of the four packed per particle.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'dist.inc'
      double precision mass(maxn), vx(dim,maxn), u(maxn), rho(maxn)
      integer nw, i, d
      parameter (nw = dim + 3)
      double precision buf(nw, maxn)
      save buf

      do i = 1, dist_nl
        buf(1, i) = mass(i)
        do d = 1, dim
          buf(1+d, i) = vx(d, i)
        enddo
        buf(dim+2, i) = u(i)
        buf(dim+3, i) = rho(i)
      enddo
      call dist_ghosts_double(nw, buf)
      do i = dist_nl + 1, dist_nl + dist_ng
        mass(i) = buf(1, i)
        do d = 1, dim
          vx(d, i) = buf(1+d, i)
        enddo
        u(i) = buf(dim+2, i)
        rho(i) = buf(dim+3, i)
      enddo
      end
