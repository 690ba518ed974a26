c-----------------------------------------------------------------------
      subroutine output(x, vx, mass, rho, p, u, c, itype, hsml, ntotal)
c-----------------------------------------------------------------------
c     Save the state of the real particles to f_xv.dat, f_state.dat and
c     f_other.dat in the run directory (the original: ../data/), each
c     save replacing the previous one.  f_xv.dat starts with the count.
c
c     x      coordinates of particles                           [in]
c     vx     velocities of particles                            [in]
c     mass   mass of particles                                  [in]
c     rho    densities of particles                             [in]
c     p      pressure of particles                              [in]
c     u      internal energy of particles                       [in]
c     c      sound velocity of particles (not used)             [in]
c     itype  types of particles                                 [in]
c     hsml   smoothing lengths of particles                     [in]
c     ntotal total particle number                              [in]
c
c     Our additions, both off unless the namelist asks for them: with
c     series, the same three files are also written with the step number
c     in their names (f_xv_00001000.dat, ...), from step series_from on,
c     so that a run keeps its history (the cavity's time averages); with
c     vtk, vtk_write adds a VTK file of real and virtual particles.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim, maxn), vx(dim, maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), hsml(maxn)
      character*9 tag

      call output_files(x, vx, mass, rho, p, u, itype, hsml, ntotal,
     &                  '')
      if (run_series .and. run_istep.ge.run_sfrom) then
        write(tag,'(a,i8.8)') '_', run_istep
        call output_files(x, vx, mass, rho, p, u, itype, hsml, ntotal,
     &                    tag)
      endif
      if (run_vtk) then
        call vtk_write(x, vx, mass, rho, p, u, itype, hsml,
     &                 ntotal + run_nvirt)
      endif
      end

c-----------------------------------------------------------------------
      subroutine output_files(x, vx, mass, rho, p, u, itype, hsml,
     &           ntotal, tag)
c-----------------------------------------------------------------------
c     Write f_xv<tag>.dat, f_state<tag>.dat and f_other<tag>.dat, with
c     the original's records and FORMATs.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), ntotal
      double precision x(dim, maxn), vx(dim, maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      character*(*) tag
      integer i, d

      open(1, file=trim(run_dir)//'/f_xv'//tag//'.dat',
     &     status='replace')
      open(2, file=trim(run_dir)//'/f_state'//tag//'.dat',
     &     status='replace')
      open(3, file=trim(run_dir)//'/f_other'//tag//'.dat',
     &     status='replace')

      write(1,*) ntotal
      do i = 1, ntotal
        write(1,1001) i, (x(d, i), d=1,dim), (vx(d, i), d = 1, dim)
        write(2,1002) i, mass(i), rho(i), p(i), u(i)
        write(3,1003) i, itype(i), hsml(i)
      enddo

1001  format(1x, I6, 6(2x, e14.8))
1002  format(1x, I6, 7(2x, e14.8))
1003  format(1x, I6, 2x, I4, 2x, e14.8)

      close(1)
      close(2)
      close(3)
      end
