! run.inc: the run configuration (our addition to the original code).
! run_config fills it from the optional namelist file named on the
! command line; without one it holds the book's values.  Written with
! '!' comments and no continued statement, like param.inc, so that
! fixed-form and free-form sources can both include it.
!
! run_dt       time step
! run_n        scene size: shock tube, all particles; cavity, per side
! run_steps    number of steps (when run_asksteps is .false.)
! run_pstep    steps between screen prints (the integrator's cadence)
! run_sstep    steps between saves of the particle state
! run_nml      .true. when a namelist file was given
! run_asksteps .true. when the step count is read from standard input
! run_dir      directory of every file the program reads or writes
      double precision run_dt
      integer run_n, run_steps, run_pstep, run_sstep
      logical run_nml, run_asksteps
      character*256 run_dir
      common /sphrun/ run_dt, run_n, run_steps, run_pstep, run_sstep
      common /sphrun/ run_nml, run_asksteps
      common /sphdir/ run_dir
!
! Options of the accuracy study and the hard cases (our additions, all
! off by default, so that a run without them writes what it always did):
! run_guard    relative growth of the total energy that stops the run
!              (0: no energy check; the finite-state check is always on)
! run_sfrom    first step whose save also writes numbered copies
! run_refine   .true.: n refines the book's domain instead of growing it
! run_vtk      .true.: VTK particle files at every save
! run_series   .true.: numbered copies of the f_*.dat files at saves
      double precision run_guard
      integer run_sfrom
      logical run_refine, run_vtk, run_series
      common /sphopt/ run_guard, run_sfrom
      common /sphopt/ run_refine, run_vtk, run_series
!
! run_sguard   multiple of the reference speed (the largest initial
!              speed of a real particle or speed of a virtual one) that
!              no real particle may exceed (0: no speed check)
! run_cscale   factor on the artificial water's sound speed c = 0.01
!              (1: the book's)
      double precision run_sguard, run_cscale
      common /sphsgd/ run_sguard, run_cscale
!
! run_hfac     the shock tube's h in units of its left (dense) spacing,
!              the same for every particle; -huge(1.d0) when the key
!              h_factor is absent: the book's h = 0.015 (8 spacings)
      double precision run_hfac
      common /sphhdx/ run_hfac
!
! The current state of the run, for the writers that need it:
! run_time     time at the end of the step last completed
! run_istep    number of that step (0 before the first)
! run_nvirt    number of virtual particles of the last step
      double precision run_time
      integer run_istep, run_nvirt
      common /sphnow/ run_time, run_istep, run_nvirt
