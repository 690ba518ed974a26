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
