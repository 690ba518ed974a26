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
c     and the options of the accuracy study and the hard cases (our
c     additions, see legacy_sph/README.md):
c
c       refine      .true.: n particles refine the book's domain (tube
c                   [-0.6, 0.6], cavity side 1e-3) with h, the spacing
c                   and the default dt scaled, instead of growing it
c       vtk         .true.: VTK particle files (.vtu and a .pvd series)
c       series      .true.: numbered copies of the f_*.dat files
c       series_from first step whose save makes the numbered copies
c       guard       relative growth of the total energy that stops the
c                   run (0, the default: no energy check)
c       speed_guard multiple of the reference speed (largest initial or
c                   wall speed) that stops the run when a particle
c                   exceeds it (0, the default: no speed check)
c       sound_scale factor on the artificial water's sound speed
c                   (1, the default: the book's c = 0.01)
c       h_factor    shock tube: h of every particle in units of the
c                   left (dense) spacing (absent: the book's h, 8)
c
c     Absent keys keep their defaults.  Every problem found here ends
c     the program with a one-line message and exit status 1.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      character*256 fname, dir
      character*300 msg
      integer nargs, n, steps, pstep, sstep, nvirt, sfrom
      double precision dt, total, guard, dtabsent, sguard, cscale
      logical refine, vtk, series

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
      run_guard = 0.d0
      run_sguard = 0.d0
      run_cscale = 1.d0
      run_hfac = -huge(1.d0)
      run_sfrom = 0
      run_refine = .false.
      run_vtk = .false.
      run_series = .false.
      run_time = 0.d0
      run_istep = 0
      run_nvirt = 0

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
c     -huge marks an absent dt, whose default then depends on refine.
      dtabsent = -huge(1.d0)
      dt = dtabsent
c     -huge(0) marks "steps absent": the count is then read from stdin.
      steps = -huge(0)
      pstep = run_pstep
      sstep = run_sstep
      dir = ' '
      refine = .false.
      vtk = .false.
      series = .false.
      sfrom = 0
      guard = 0.d0
      sguard = 0.d0
      cscale = 1.d0
      call read_run_nml(fname, n, dt, steps, pstep, sstep, dir,
     &                  refine, vtk, series, sfrom, guard, sguard,
     &                  cscale)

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
c     Without a dt the book's, which refine scales with the spacing:
c     by 400/n in the tube (the acoustic limit), by (40/n)**2 in the
c     cavity (the viscous limit dt < h**2/(8 nu) binds there).
      if (dt.eq.dtabsent) then
        dt = run_dt
        if (refine .and. shocktube) then
          dt = run_dt*(400.d0/dble(n))
        else if (refine) then
          dt = run_dt*(40.d0/dble(n))**2
        endif
      endif
      if (.not.(dt.gt.0.d0)) then
        call run_fail('dt must be positive')
      endif
      if (.not.(guard.ge.0.d0)) then
        call run_fail('guard must not be negative')
      endif
      if (.not.(sguard.ge.0.d0)) then
        call run_fail('speed_guard must not be negative')
      endif
      if (.not.(cscale.gt.0.d0)) then
        call run_fail('sound_scale must be positive')
      endif
c     h_factor sets the one h of the book tube; 2h, the cubic spline's
c     reach, must stay within the tube's 1.6 n left spacings.
      if (run_hfac.ne.-huge(1.d0)) then
        if (.not.shocktube) call run_fail('h_factor is a key of the '//
     &    'shock tube, not of this scene')
        if (scene_case.ne.0) call run_fail('h_factor applies to the '//
     &    'book tube (scene_case = 0), not to a hard case')
        if (.not.(run_hfac.gt.0.d0)) then
          call run_fail('h_factor must be positive')
        endif
        if (.not.(run_hfac.le.0.8d0*dble(n))) then
          write(msg,'(a,i0,a,f0.1,a)') 'h_factor is too large for n'//
     &      ' = ', n, ': h would exceed half the tube (at most ',
     &      0.8d0*dble(n), ' left spacings)'
          call run_fail(msg)
        endif
      endif
      if (sfrom.lt.0) call run_fail('series_from must not be '//
     &                              'negative')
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
      run_refine = refine
      run_vtk = vtk
      run_series = series
      run_sfrom = sfrom
      run_guard = guard
      run_sguard = sguard
      run_cscale = cscale
      if (dir.eq.' ') then
        call run_dir_make(run_dir)
      else
        run_dir = dir
        call run_dir_check(run_dir)
      endif
      end

c-----------------------------------------------------------------------
      subroutine run_begin(dt)
c-----------------------------------------------------------------------
c     The main program's first call: the run configuration (run_config)
c     and the part timers (part_init).
c
c     dt  time step: the book's single-precision literal of the scene,
c         or the namelist's dt                                   [out]
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      double precision dt

      call run_config
      call part_init
      dt = run_dt
      end

c-----------------------------------------------------------------------
      subroutine run_segment(maxtimestep, ios, ntotal, x, hsml, dt)
c-----------------------------------------------------------------------
c     Before each run segment of the main program: the step count, then
c     room in the link_list grid for that many steps (geom_reach).
c
c     maxtimestep  steps of the segment: as read from standard input
c                  (checked here), or the namelist's steps     [in/out]
c     ios          iostat of that read (not used with a namelist's
c                  steps)                                          [in]
c     ntotal, x, hsml, dt  the main program's                      [in]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer maxtimestep, ios, ntotal
      double precision x(dim,maxn), hsml(maxn), dt

      if (run_asksteps) then
        if (ios.ne.0) then
          call run_fail('cannot read the number of time steps from '//
     &                  'standard input')
        endif
        if (maxtimestep.lt.0) then
          call run_fail('the number of time steps must not be negative')
        endif
      else
        maxtimestep = run_steps
      endif
      call geom_reach(ntotal, x, hsml, maxtimestep, dt)
      end

c-----------------------------------------------------------------------
      subroutine read_run_nml(fname, n, dt, steps, pstep, sstep, dir,
     &           refine, vtk, series, series_from, guard, speed_guard,
     &           sound_scale)
c-----------------------------------------------------------------------
c     Read the &run group of file fname.  The variables carry the
c     defaults in and the values out (h_factor through run.inc's
c     run_hfac).  This routine does not include param.inc, because the
c     namelist keys print_step and save_step are PARAMETER names there.
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      character*(*) fname, dir
      integer n, steps, pstep, sstep, series_from
      double precision dt, guard, speed_guard, sound_scale
      logical refine, vtk, series
      integer print_step, save_step, ios, unit
      character*256 output_dir
      character*200 iom
      double precision h_factor
      namelist /run/ n, dt, steps, print_step, save_step, output_dir,
     &     refine, vtk, series, series_from, guard, speed_guard,
     &     sound_scale
      namelist /run/ h_factor

      print_step = pstep
      save_step = sstep
      output_dir = dir
      h_factor = run_hfac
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
     &    ' (keys: n, dt, steps, print_step, save_step, output_dir,'//
     &    ' refine, vtk, series, series_from, guard, speed_guard,'//
     &    ' sound_scale, h_factor)')
      endif
      close(unit)
      pstep = print_step
      sstep = save_step
      dir = output_dir
      run_hfac = h_factor
      end

c-----------------------------------------------------------------------
      subroutine run_dir_make(dir)
c-----------------------------------------------------------------------
c     The default directory data/ is created when it is missing, by the
c     C library's mkdir (POSIX), which prints nothing: the one line on
c     failure is ours.  Not execute_command_line('mkdir ...'), which
c     flang-new 16 does not implement.  511 is the mode 0777, which the
c     umask narrows as it does for the mkdir command.
c-----------------------------------------------------------------------
      use iso_c_binding, only: c_int, c_char, c_null_char
      implicit none
      interface
        function c_mkdir(path, mode) bind(c, name='mkdir')
          import c_int, c_char
          integer(c_int) c_mkdir
          character(kind=c_char) path(*)
          integer(c_int), value :: mode
        end function c_mkdir
      end interface
      character*(*) dir
      logical there
      integer ios

      inquire(file=trim(dir), exist=there)
      if (.not.there) then
        ios = c_mkdir(trim(dir)//c_null_char, 511_c_int)
        inquire(file=trim(dir)//'/.', exist=there)
        if (.not.there) then
          call run_fail('output directory '//trim(dir)//
     &                  ' cannot be created')
        endif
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
        inquire(file=trim(dir), exist=there)
        if (there) then
          call run_fail('output directory '//trim(dir)//
     &                  ' is not a directory')
        endif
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
