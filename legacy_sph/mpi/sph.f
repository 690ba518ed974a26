c-----------------------------------------------------------------------
      program SPH
c-----------------------------------------------------------------------
c     The SPH driver of src/sph.f over MPI ranks: the same run, with
c     the particles spread over the ranks by bgrid_mpi (dist.f90) and
c     every file written by rank 0 from the gathered fields, byte for
c     byte those of the one-process program.
c
c     What differs from src/sph.f, and why:
c     - dist_begin, dist_end: MPI and the finder around the run;
c       dist_run_begin runs run_begin on one rank after the other (it
c       makes the output folder and tries a file in it).
c     - Rank 0 alone sets up the particles (input, which writes the
c       ini_ files) and holds them all, with global ids 1..ntotal;
c       the first step of time_integration spreads them.
c     - Rank 0 reads standard input (which mpiexec gives it alone)
c       and broadcasts the step count and the "run more?" answer.
c     - dist_output: the fields gathered on rank 0, which calls the
c       book's output.
c     - Only rank 0 writes to standard output.
c
c     The arrays are those of src/sph.f, SAVEd; each rank uses the
c     slots of its own particles and their ghosts (dist.inc).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      include 'dist.inc'
      integer ntotal, itype(maxn), maxtimestep, yesorno, ios, i, k(3)
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), s(maxn), e(maxn),
     &     hsml(maxn), dt, s1, s2
      save x, vx, mass, rho, p, u, c, s, e, hsml, itype
      character*53 stars
      parameter (stars = '  '//
     &     '***************************************************')

      ios = 0
      maxtimestep = 0
      yesorno = 0
      call dist_begin
      call dist_run_begin(dt)
      if (dist_rank.eq.0) then
        call time_print
        call time_elapsed(s1)
        call part_effects
        call input(x, vx, mass, rho, p, u, itype, hsml, ntotal)
        dist_nl = ntotal
        dist_nlr = ntotal
        do i = 1, ntotal
          dist_gid(i) = i
        enddo
      endif
      k(1) = ntotal
      call dist_bcast_int(1, k)
      ntotal = k(1)
      dist_nreal = ntotal

1     continue
      if (dist_rank.eq.0 .and. run_asksteps) then
        write(*,*) stars
        write(*,*)'          Please input the maximal time steps '
        write(*,*) stars
        read(*,*,iostat=ios) maxtimestep
      endif
      k(1) = maxtimestep
      k(2) = ios
      call dist_bcast_int(2, k)
      maxtimestep = k(1)
      ios = k(2)
      call run_segment(maxtimestep, ios, dist_nlr, x, hsml, dt)

      call time_integration(x, vx, mass, rho, p, u, c, s, e, itype,
     &     hsml, ntotal, maxtimestep, dt)
      call dist_output(x, vx, mass, rho, p, u, c, itype, hsml)

      if (.not.run_nml) then
        if (dist_rank.eq.0) then
          write(*,*) stars
          write(*,*) 'Are you going to run more time steps ? '//
     &               '(0=No, 1=yes)'
          write(*,*) stars
          read(*,*,iostat=ios) yesorno
          if (ios.ne.0) yesorno = 0
        endif
        k(1) = yesorno
        call dist_bcast_int(1, k)
        yesorno = k(1)
        if (yesorno.ne.0) goto 1
      endif

      if (dist_rank.eq.0) then
        call time_print
        call time_elapsed(s2)
        write(*,*)'        Elapsed CPU time = ', s2-s1
        call part_report
      endif
      call dist_end
      end
