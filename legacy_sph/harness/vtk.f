c-----------------------------------------------------------------------
      subroutine vtk_write(x, vx, mass, rho, p, u, itype, hsml, npart)
c-----------------------------------------------------------------------
c     VTK XML particle output (our addition, namelist vtk = .true.):
c     the file sph_<step>.vtu of the current step in the run directory,
c     and the series sph.pvd that lists every .vtu of the run with its
c     time, rewritten at each call, so that ParaView opens the run as
c     one time series.  Called by output at every save.
c
c     x      coordinates of particles                           [in]
c     vx     velocities of particles                            [in]
c     mass   mass of particles                                  [in]
c     rho    densities of particles                             [in]
c     p      pressure of particles                              [in]
c     u      internal energy of particles                       [in]
c     itype  types of particles (negative: virtual)             [in]
c     hsml   smoothing lengths of particles                     [in]
c     npart  particles to write: the real ones and the virtual
c            ones of the last step after them                   [in]
c
c     The .vtu is an UnstructuredGrid of one vertex cell per particle,
c     ASCII, with the point coordinates (3 components, zeros beyond dim)
c     and the point arrays density, pressure, internal_energy, velocity
c     (3 components), mass, smoothing_length and type.  The values are
c     the saved state of output (mixed time levels, see
c     legacy_sph/README.md).  A second call for the same step (the save
c     at the end of a segment) rewrites its file and adds no entry.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer itype(maxn), npart
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), hsml(maxn)
      integer maxsaves
      parameter (maxsaves = 100000)
      integer nsaves, steps(maxsaves), k, unit
      double precision times(maxsaves)
      character*20 name
      save nsaves, steps, times
      data nsaves /0/

      write(name,'(a,i8.8,a)') 'sph_', run_istep, '.vtu'
      if (nsaves.eq.0) then
        nsaves = 1
      else if (steps(nsaves).ne.run_istep) then
        if (nsaves.eq.maxsaves) then
          call run_fail('vtk: more than 100000 saves in one run')
        endif
        nsaves = nsaves + 1
      endif
      steps(nsaves) = run_istep
      times(nsaves) = run_time

      open(newunit=unit, file=trim(run_dir)//'/'//trim(name),
     &     status='replace')
      write(unit,'(a)') '<?xml version="1.0"?>'
      write(unit,'(a)') '<VTKFile type="UnstructuredGrid" '//
     &  'version="0.1" byte_order="LittleEndian">'
      write(unit,'(a)') '<UnstructuredGrid>'
      write(unit,'(a,i0,a,i0,a)') '<Piece NumberOfPoints="', npart,
     &  '" NumberOfCells="', npart, '">'

      write(unit,'(a)') '<Points>'
      call vtk_vector(unit, '', x, npart)
      write(unit,'(a)') '</Points>'

c     One vertex (VTK cell type 1) per particle.
      write(unit,'(a)') '<Cells>'
      write(unit,'(a)') '<DataArray type="Int32" '//
     &  'Name="connectivity" format="ascii">'
      write(unit,101) (k - 1, k = 1, npart)
      write(unit,'(a)') '</DataArray>'
      write(unit,'(a)') '<DataArray type="Int32" '//
     &  'Name="offsets" format="ascii">'
      write(unit,101) (k, k = 1, npart)
      write(unit,'(a)') '</DataArray>'
      write(unit,'(a)') '<DataArray type="UInt8" '//
     &  'Name="types" format="ascii">'
      write(unit,101) (1, k = 1, npart)
      write(unit,'(a)') '</DataArray>'
      write(unit,'(a)') '</Cells>'

      write(unit,'(a)') '<PointData Scalars="density" '//
     &  'Vectors="velocity">'
      call vtk_scalar(unit, 'density', rho, npart)
      call vtk_scalar(unit, 'pressure', p, npart)
      call vtk_scalar(unit, 'internal_energy', u, npart)
      call vtk_vector(unit, 'velocity', vx, npart)
      call vtk_scalar(unit, 'mass', mass, npart)
      call vtk_scalar(unit, 'smoothing_length', hsml, npart)
      write(unit,'(a)') '<DataArray type="Int32" Name="type" '//
     &  'format="ascii">'
      write(unit,101) (itype(k), k = 1, npart)
      write(unit,'(a)') '</DataArray>'
      write(unit,'(a)') '</PointData>'

      write(unit,'(a)') '</Piece>'
      write(unit,'(a)') '</UnstructuredGrid>'
      write(unit,'(a)') '</VTKFile>'
      close(unit)

c     The series, with every file written so far.
      open(newunit=unit, file=trim(run_dir)//'/sph.pvd',
     &     status='replace')
      write(unit,'(a)') '<?xml version="1.0"?>'
      write(unit,'(a)') '<VTKFile type="Collection" version="0.1" '//
     &  'byte_order="LittleEndian">'
      write(unit,'(a)') '<Collection>'
      do k = 1, nsaves
        write(unit,102) times(k), steps(k)
      enddo
      write(unit,'(a)') '</Collection>'
      write(unit,'(a)') '</VTKFile>'
      close(unit)

101   format(10(1x,i0))
102   format('<DataSet timestep="',es15.8e3,'" group="" part="0" ',
     &       'file="sph_',i8.8,'.vtu"/>')
      end

c-----------------------------------------------------------------------
      subroutine vtk_scalar(unit, name, a, npart)
c-----------------------------------------------------------------------
c     One Float64 point array of the .vtu, six values per line.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer unit, npart
      character*(*) name
      double precision a(maxn)
      integer k

      write(unit,'(a)') '<DataArray type="Float64" Name="'//name//
     &  '" format="ascii">'
      write(unit,100) (a(k), k = 1, npart)
      write(unit,'(a)') '</DataArray>'
100   format(6(1x,es16.8e3))
      end

c-----------------------------------------------------------------------
      subroutine vtk_vector(unit, name, a, npart)
c-----------------------------------------------------------------------
c     One Float64 point array of 3 components (zeros beyond dim), one
c     point per line; without a name for the Points of the .vtu.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer unit, npart
      character*(*) name
      double precision a(dim,maxn)
      integer i, d
      double precision pt(3)

      if (len(name).eq.0) then
        write(unit,'(a)') '<DataArray type="Float64" '//
     &    'NumberOfComponents="3" format="ascii">'
      else
        write(unit,'(a)') '<DataArray type="Float64" Name="'//name//
     &    '" NumberOfComponents="3" format="ascii">'
      endif
      do i = 1, npart
        do d = 1, 3
          pt(d) = 0.d0
        enddo
        do d = 1, dim
          pt(d) = a(d,i)
        enddo
        write(unit,100) (pt(d), d = 1, 3)
      enddo
      write(unit,'(a)') '</DataArray>'
100   format(3(1x,es16.8e3))
      end
