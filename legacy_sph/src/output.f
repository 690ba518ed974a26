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
c     out_extra (our addition) then writes the files the namelist may
c     ask for: numbered copies of these three (series) and VTK (vtk).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itype(maxn), ntotal
      double precision x(dim, maxn), vx(dim, maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), hsml(maxn)
      integer i, d

      call run_open3('f_', '', 'replace')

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
      call out_extra(x, vx, mass, rho, p, u, itype, hsml, ntotal)
      end
