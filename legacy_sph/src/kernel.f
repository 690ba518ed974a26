c-----------------------------------------------------------------------
      subroutine kernel(r,dx,hsml,w,dwdx)
c-----------------------------------------------------------------------
c     Smoothing kernel W(r,h) and its gradient with respect to x_i.
c
c     skf = 1: cubic spline (Monaghan and Lattanzio 1985), support 2h
c     skf = 2: Gaussian (Gingold and Monaghan 1981), support 3h
c     skf = 3: quintic spline (Morris 1997), support 3h
c
c     r    : distance |x_i - x_j|                               [in]
c     dx   : x_i - x_j                                          [in]
c     hsml : smoothing length                                   [in]
c     w    : kernel value                                       [out]
c     dwdx : gradient of the kernel with respect to x_i         [out]
c
c     The constants are default REAL literals and the expressions keep
c     the original evaluation order, because the pair finders promise
c     the same bits.  The quintic gradient in 0 <= q <= 1 is the one the
c     original codes (see legacy_sph/README.md).  No branch that can be
c     reached with r = 0 divides by r.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'

      double precision r, dx(dim), hsml, w, dwdx(dim)
      integer i
      double precision q, factor

      q = r/hsml
      w = 0.e0
      do i = 1, dim
        dwdx(i) = 0.e0
      enddo

      if (skf.eq.1) then

        if (dim.eq.1) then
          factor = 1.e0/hsml
        elseif (dim.eq.2) then
          factor = 15.e0/(7.e0*pi*hsml*hsml)
        elseif (dim.eq.3) then
          factor = 3.e0/(2.e0*pi*hsml*hsml*hsml)
        else
          print *,' >>> Error <<< : Wrong dimension: Dim =',dim
          stop
        endif
        if (q.ge.0.and.q.le.1.e0) then
          w = factor * (2./3. - q*q + q**3 / 2.)
          do i = 1, dim
            dwdx(i) = factor * (-2.+3./2.*q)/hsml**2 * dx(i)
          enddo
        else if (q.gt.1.e0.and.q.le.2) then
          w = factor * 1.e0/6.e0 * (2.-q)**3
          do i = 1, dim
            dwdx(i) =-factor * 1.e0/6.e0 * 3.*(2.-q)**2/hsml * (dx(i)/r)
          enddo
        endif

      else if (skf.eq.2) then

        factor = 1.e0 / (hsml**dim * pi**(dim/2.))
        if (q.ge.0.and.q.le.3) then
          w = factor * exp(-q*q)
          do i = 1, dim
            dwdx(i) = w * ( -2.* dx(i)/hsml/hsml)
          enddo
        endif

      else if (skf.eq.3) then

        if (dim.eq.1) then
          factor = 1.e0 / (120.e0*hsml)
        elseif (dim.eq.2) then
          factor = 7.e0 / (478.e0*pi*hsml*hsml)
        elseif (dim.eq.3) then
          factor = 1.e0 / (120.e0*pi*hsml*hsml*hsml)
        else
          print *,' >>> Error <<< : Wrong dimension: Dim =',dim
          stop
        endif
        if (q.ge.0.and.q.le.1) then
          w = factor * ( (3-q)**5 - 6*(2-q)**5 + 15*(1-q)**5 )
          do i = 1, dim
            dwdx(i) = factor * ( (-120 + 120*q - 50*q**2)
     &                / hsml**2 * dx(i) )
          enddo
        else if ((q.gt.1).and.(q.le.2)) then
          w = factor * ( (3-q)**5 - 6*(2-q)**5 )
          do i = 1, dim
            dwdx(i) = factor * (-5*(3-q)**4 + 30*(2-q)**4)
     &                / hsml * (dx(i)/r)
          enddo
        else if ((q.gt.2).and.(q.le.3)) then
          w = factor * (3-q)**5
          do i = 1, dim
            dwdx(i) = factor * (-5*(3-q)**4) / hsml * (dx(i)/r)
          enddo
        endif

      endif

      end
