c-----------------------------------------------------------------------
      subroutine kernel(r,dx,hsml,w,dwdx)
c-----------------------------------------------------------------------
c     A program's modified kernel, for the tests of the own-kernel
c     drop-in: a tent W = (2 - q)/(4 h**dim) on the cubic spline's
c     support.  Any change from the legacy kernel would do; the point
c     is that only the own-kernel variant reproduces it.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      double precision r, dx(dim), hsml, w, dwdx(dim)
      double precision q
      integer d

      q = r/hsml
      w = 0.d0
      do d = 1, dim
        dwdx(d) = 0.d0
      enddo
      if (q .lt. 2.d0) then
        w = (2.d0 - q)/(4.d0*hsml**dim)
        if (r .gt. 0.d0) then
          do d = 1, dim
            dwdx(d) = -dx(d)/(r*4.d0*hsml**dim*hsml)
          enddo
        endif
      endif
      end
