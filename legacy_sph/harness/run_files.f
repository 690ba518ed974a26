c-----------------------------------------------------------------------
c     The files of a run (our addition): where they live, and the extra
c     files of the accuracy study.
c
c     run_open3(prefix, suffix, status)   open units 1, 2, 3 on the
c                                         run directory's three files
c     out_extra(x, ..., ntotal)           after a save: numbered copies
c                                         and VTK, if asked for
c     run_note_virt(nvirt)                the virtual particle count of
c                                         the step, for the VTK files
c-----------------------------------------------------------------------
      subroutine run_open3(prefix, suffix, status)
c-----------------------------------------------------------------------
c     Open unit 1 on <prefix>xv<suffix>.dat, 2 on <prefix>state<suffix>
c     .dat and 3 on <prefix>other<suffix>.dat in the run directory
c     (run.inc: data/ or the namelist's output_dir), where the original
c     opened ../data/<name>.  status is that of OPEN: 'old' to read
c     (a missing file stops the run with one line), 'replace' to write.
c
c     prefix, suffix  parts of the names: 'f_' and '' for f_xv.dat,
c                     'ini_' and '' for ini_xv.dat, '' and '_vp' for
c                     xv_vp.dat, ...                              [in]
c     status          'old' or 'replace'                          [in]
c-----------------------------------------------------------------------
      implicit none
      character*(*) prefix, suffix, status

      call run_open(1, prefix//'xv'//suffix//'.dat', status)
      call run_open(2, prefix//'state'//suffix//'.dat', status)
      call run_open(3, prefix//'other'//suffix//'.dat', status)
      end

c-----------------------------------------------------------------------
      subroutine run_open(unit, name, status)
c-----------------------------------------------------------------------
c     Open unit on file name of the run directory (see run_open3).
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      integer unit
      character*(*) name, status
      integer ios

      if (status.eq.'old') then
        open(unit, file=trim(run_dir)//'/'//name, status='old',
     &       iostat=ios)
        if (ios.ne.0) call run_fail('cannot open '//trim(run_dir)//
     &                              '/'//name)
      else
        open(unit, file=trim(run_dir)//'/'//name, status=status)
      endif
      end

c-----------------------------------------------------------------------
      subroutine out_extra(x, vx, mass, rho, p, u, itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     Called by output after it has written (and closed) f_xv.dat,
c     f_state.dat and f_other.dat; arguments as for output.  Both parts
c     are off unless the namelist asks for them:
c
c     series  copies of the three files with the step number in their
c             names (f_xv_00001000.dat, ...), from step series_from on,
c             so that a run keeps its history (the cavity's time
c             averages).  They are byte copies of the saved files.
c     vtk     vtk_write's file of the real particles and the virtual
c             ones of the step (run_nvirt).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim, maxn), vx(dim, maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      character*9 tag

      if (run_series .and. run_istep.ge.run_sfrom) then
        write(tag,'(a,i8.8)') '_', run_istep
        call run_copy('f_xv.dat', 'f_xv'//tag//'.dat')
        call run_copy('f_state.dat', 'f_state'//tag//'.dat')
        call run_copy('f_other.dat', 'f_other'//tag//'.dat')
      endif
      if (run_vtk) then
        call vtk_write(x, vx, mass, rho, p, u, itype, hsml,
     &                 ntotal + run_nvirt)
      endif
      end

c-----------------------------------------------------------------------
      subroutine run_copy(from, to)
c-----------------------------------------------------------------------
c     Copy file from of the run directory to file to, record by record
c     and byte for byte.  Non-advancing reads give each record's exact
c     length (size=), so no trailing blank is added or lost, whatever
c     the record length.  The iostat codes are compared with those of
c     iso_fortran_env, since flang-new 16 lacks is_iostat_eor/_end.
c-----------------------------------------------------------------------
      use iso_fortran_env, only: iostat_eor, iostat_end
      implicit none
      include 'run.inc'
      character*(*) from, to
      character*256 buf
      integer uin, uout, ios, n

      open(newunit=uin, file=trim(run_dir)//'/'//from, status='old',
     &     action='read', iostat=ios)
      if (ios.ne.0) call run_fail('cannot open '//trim(run_dir)//'/'//
     &                            from)
      open(newunit=uout, file=trim(run_dir)//'/'//to,
     &     status='replace')
10    continue
      n = 0
      read(uin, '(a)', advance='no', size=n, iostat=ios) buf
      if (ios.eq.0) then
c       The record goes on beyond the buffer.
        write(uout, '(a)', advance='no') buf(1:n)
        goto 10
      else if (ios.eq.iostat_eor) then
        write(uout, '(a)') buf(1:n)
        goto 10
      else if (ios.ne.iostat_end) then
        call run_fail('cannot read '//trim(run_dir)//'/'//from)
      endif
      close(uin)
      close(uout)
      end

c-----------------------------------------------------------------------
      subroutine run_note_virt(nvirt)
c-----------------------------------------------------------------------
c     nvirt  number of virtual particles of this step               [in]
c-----------------------------------------------------------------------
      implicit none
      include 'run.inc'
      integer nvirt

      run_nvirt = nvirt
      end
