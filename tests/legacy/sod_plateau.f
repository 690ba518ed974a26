c-----------------------------------------------------------------------
      program sod_plateau
c-----------------------------------------------------------------------
c     Density of the book shock tube at t = 0.2 (40 steps) on the two
c     plateaus of the exact Riemann solution (gamma = 1.4, Toro):
c
c       rho*L = 0.5466630 between the rarefaction tail (x = -0.0751) and
c             the contact (x = 0.1346), checked on [-0.02, 0.09];
c       rho*R = 0.4573279 between the contact and the shock
c             (x = 0.2969), checked on [0.16, 0.25].
c
c     The windows keep about 4h = 0.06 from the waves, which the
c     artificial viscosity and h = 0.015 smear.  Every particle of a
c     window must lie within 2.5 % of the exact value and the window's
c     mean within 1 %.  Reads data/f_xv.dat and data/f_state.dat of the
c     working directory; exit status 1 on failure.
c-----------------------------------------------------------------------
      implicit none
      integer maxp
      parameter (maxp = 100000)
      integer n, i, k, ios
      double precision x, v, m, rho, p, u

      double precision xl(2), xr(2), exact(2), sum(2), worst(2)
      integer cnt(2)
      data xl /-0.02d0, 0.16d0/, xr /0.09d0, 0.25d0/
      data exact /0.5466630d0, 0.4573279d0/

      open(1, file='data/f_xv.dat', status='old', iostat=ios)
      if (ios.ne.0) call fail('cannot open data/f_xv.dat')
      open(2, file='data/f_state.dat', status='old', iostat=ios)
      if (ios.ne.0) call fail('cannot open data/f_state.dat')
      read(1,*) n
      if (n.lt.1 .or. n.gt.maxp) call fail('bad particle count')
      do k = 1, 2
        sum(k) = 0.d0
        worst(k) = 0.d0
        cnt(k) = 0
      enddo
      do i = 1, n
        read(1,*) k, x, v
        read(2,*) k, m, rho, p, u
        do k = 1, 2
          if (x.ge.xl(k) .and. x.le.xr(k)) then
            cnt(k) = cnt(k) + 1
            sum(k) = sum(k) + rho
            worst(k) = max(worst(k), abs(rho - exact(k))/exact(k))
          endif
        enddo
      enddo
      do k = 1, 2
        if (cnt(k).lt.5) call fail('under 5 particles on a plateau')
        write(*,'(a,i1,a,i3,a,f9.6,a,f9.6,a,f7.4,a)') ' plateau ', k,
     &    ':', cnt(k), ' particles, mean', sum(k)/cnt(k), ' exact',
     &    exact(k), ', worst', 100.d0*worst(k), ' %'
        if (worst(k).gt.0.025d0) call fail('a particle off by > 2.5 %')
        if (abs(sum(k)/cnt(k) - exact(k)).gt.0.01d0*exact(k))
     &    call fail('a plateau mean off by more than 1 %')
      enddo
      end

      subroutine fail(msg)
      implicit none
      character*(*) msg
      write(0,'(a)') ' sod_plateau: '//msg
      call exit(1)
      end
