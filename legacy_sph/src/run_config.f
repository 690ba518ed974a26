c-----------------------------------------------------------------------
      subroutine run_config
c-----------------------------------------------------------------------
c     Set the run configuration (run.inc) before anything else runs.
c
c     Without a command-line argument the run is the book's: the scene's
c     size, dt, print_step and save_step of param.inc, the step count
c     read from standard input, files in data/ (created if missing).
c     With one argument, it names a namelist file with the group &run:
c
c       n           shock tube: all particles (a multiple of 5, 80 %
c                   of them on the high-density side); cavity:
c                   particles per side
c       dt          time step
c       steps       number of steps (otherwise read from stdin)
c       print_step  steps between screen prints
c       save_step   steps between saves of the particle state
c       output_dir  existing, writable directory for every file
c
c     Absent keys keep their defaults.  Every problem found here ends
c     the program with a one-line message and exit status 1.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      character*256 fname, dir
      character*300 msg
      integer nargs, n, steps, pstep, sstep, nvirt
      double precision dt, total

      if (shearcavity .and. .not. shocktube) then
        run_n = 40
        run_dt = 5.e-5
      else
        run_n = 400
        run_dt = 0.005
      endif
      run_steps = 0
      run_pstep = print_step
      run_sstep = save_step
      run_nml = .false.
      run_asksteps = .true.
      run_dir = 'data'

      nargs = command_argument_count()
      if (nargs.gt.1) then
        call get_command_argument(0, fname)
        call run_fail('usage: '//trim(fname)//' [run.nml]')
      endif
      if (nargs.eq.0) then
        call run_dir_make(run_dir)
        return
      endif

      call get_command_argument(1, fname)
      run_nml = .true.
      n = run_n
      dt = run_dt
c     -huge(0) marks "steps absent": the count is then read from stdin.
      steps = -huge(0)
      pstep = run_pstep
      sstep = run_sstep
      dir = ' '
      call read_run_nml(fname, n, dt, steps, pstep, sstep, dir)

      if (shocktube) then
        if (n.lt.5 .or. mod(n,5).ne.0) then
          write(msg,'(a,i0,a)') 'n = ', n, ' is not allowed: the '//
     &      'shock tube needs a positive multiple of 5 particles'
          call run_fail(msg)
        endif
        total = dble(n)
      else
        if (n.lt.2) then
          write(msg,'(a,i0,a)') 'n = ', n, ' is not allowed: the '//
     &      'cavity needs at least 2 particles per side'
          call run_fail(msg)
        endif
        nvirt = 0
        if (virtual_part .and. .not.vp_input) nvirt = 8
        total = dble(n)*dble(n) + dble(nvirt)*dble(n)
      endif
      if (total.gt.dble(maxn)) then
        write(msg,'(a,i0,a,i0,a,i0)') 'n = ', n, ' needs ',
     &    nint(min(total,2.d9)), ' particles (virtual ones included)'//
     &    ', over maxn = ', maxn
        call run_fail(msg)
      endif
      if (.not.(dt.gt.0.d0)) then
        call run_fail('dt must be positive')
      endif
      if (steps.ne.-huge(0)) then
        if (steps.lt.0) call run_fail('steps must not be negative')
        run_steps = steps
        run_asksteps = .false.
      endif
      if (pstep.lt.1) call run_fail('print_step must be at least 1')
      if (sstep.lt.1) call run_fail('save_step must be at least 1')
      run_n = n
      run_dt = dt
      run_pstep = pstep
      run_sstep = sstep
      if (dir.eq.' ') then
        call run_dir_make(run_dir)
      else
        run_dir = dir
        call run_dir_check(run_dir)
      endif
      end

c-----------------------------------------------------------------------
      subroutine read_run_nml(fname, n, dt, steps, pstep, sstep, dir)
c-----------------------------------------------------------------------
c     Read the &run group of file fname.  The variables carry the
c     defaults in and the values out.  This routine does not include
c     param.inc, because the namelist keys print_step and save_step are
c     PARAMETER names there.
c-----------------------------------------------------------------------
      implicit none
      character*(*) fname, dir
      integer n, steps, pstep, sstep
      double precision dt
      integer print_step, save_step, ios, unit
      character*256 output_dir
      character*200 iom
      namelist /run/ n, dt, steps, print_step, save_step, output_dir

      print_step = pstep
      save_step = sstep
      output_dir = dir
      open(newunit=unit, file=fname, status='old', action='read',
     &     iostat=ios)
      if (ios.ne.0) then
        call run_fail('cannot open the namelist file '//trim(fname))
      endif
      iom = ' '
      read(unit, nml=run, iostat=ios, iomsg=iom)
      if (ios.lt.0) then
        call run_fail('no complete &run group in namelist file '//
     &                trim(fname))
      else if (ios.gt.0) then
        call run_fail('namelist file '//trim(fname)//
     &    ': unknown key or bad value: '//trim(iom)//
     &    ' (keys: n, dt, steps, print_step, save_step, output_dir)')
      endif
      close(unit)
      pstep = print_step
      sstep = save_step
      dir = output_dir
      end

c-----------------------------------------------------------------------
      subroutine run_dir_make(dir)
c-----------------------------------------------------------------------
c     The default directory data/ is created when it is missing.
c-----------------------------------------------------------------------
      implicit none
      character*(*) dir
      logical there

      inquire(file=trim(dir)//'/.', exist=there)
      if (.not.there) then
        call execute_command_line('mkdir -p '//trim(dir))
      endif
      call run_dir_check(dir)
      end

c-----------------------------------------------------------------------
      subroutine run_dir_check(dir)
c-----------------------------------------------------------------------
c     Stop unless dir is an existing directory where files can be made.
c-----------------------------------------------------------------------
      implicit none
      character*(*) dir
      logical there
      integer unit, ios

      inquire(file=trim(dir)//'/.', exist=there)
      if (.not.there) then
        call run_fail('output directory '//trim(dir)//
     &                ' does not exist')
      endif
      open(newunit=unit, file=trim(dir)//'/.sph_write_test',
     &     status='replace', iostat=ios)
      if (ios.ne.0) then
        call run_fail('output directory '//trim(dir)//
     &                ' is not writable')
      endif
      close(unit, status='delete')
      end

c-----------------------------------------------------------------------
      subroutine run_fail(msg)
c-----------------------------------------------------------------------
c     One line on standard error, then exit status 1.  exit() rather
c     than "stop 1", because gfortran's STOP adds a second line.
c-----------------------------------------------------------------------
      implicit none
      character*(*) msg

      write(0,'(a)') ' >>> ERROR <<< : '//trim(msg)
      call exit(1)
      end
