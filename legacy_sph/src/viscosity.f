c-----------------------------------------------------------------------
      subroutine viscosity(ntotal, itype, x, rho, eta)
c-----------------------------------------------------------------------
c     Dynamic viscosity of each particle by its material.
c
c     ntotal  number of particles                                 [in]
c     itype   type of particles: |1| ideal gas, |2| water         [in]
c     x       coordinates of all particles (not used)             [in]
c     rho     density (not used)                                  [in]
c     eta     dynamic viscosity                                  [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, itype(maxn)
      double precision x(dim,maxn), rho(maxn), eta(maxn)
      integer i

      do i = 1, ntotal
        if (abs(itype(i)).eq.1) then
          eta(i) = 0.
        else if (abs(itype(i)).eq.2) then
          eta(i) = 1.0e-3
        endif
      enddo
      end
