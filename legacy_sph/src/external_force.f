c-----------------------------------------------------------------------
      subroutine ext_force(ntotal, mass, x, niac, pair_i, pair_j, itype,
     &           hsml, dvxdt)
c-----------------------------------------------------------------------
c     External forces per unit mass: gravity (self_gravity) and the
c     repulsion of the virtual boundary particles (Monaghan 1994),
c     f = D*((r0/r)**p1 - (r0/r)**p2)/r**2 for r < r0, applied to the
c     real partner of every real-virtual pair.
c
c     ntotal  number of particles                                 [in]
c     mass    particle masses (not used)                          [in]
c     x       coordinates of all particles                        [in]
c     niac    number of interaction pairs                         [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     itype   type of particles (negative: virtual)               [in]
c     hsml    smoothing length (not used)                         [in]
c     dvxdt   acceleration with respect to x, y and z            [out]
c
c     r0 = 1.25e-5 is half the book cavity's spacing, hard-coded as in
c     the original, and p1, p2 are held in double precision variables,
c     so the powers are real powers.  wall_r0 scales r0 with the
c     namelist's refine (our addition), the same bits for n = 40.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), itype(maxn)
      double precision mass(maxn), x(dim,maxn), hsml(maxn),
     &     dvxdt(dim,maxn)
      integer i, j, k, d
      double precision dx(dim), rr, f, rr0, dd, p1, p2

      do i = 1, ntotal
        do d = 1, dim
          dvxdt(d, i) = 0.
        enddo
      enddo

c     Consider self-gravity or not ?

      if (self_gravity) then
        do i = 1, ntotal
          dvxdt(dim, i) = -9.8
        enddo
      endif

c     Boundary particle force and penalty anti-penetration force.

      rr0 = 1.25e-5
      call wall_r0(rr0)
      dd = 1.e-2
      call wall_strength(dd)
      p1 = 12
      p2 = 4

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        if (itype(i).gt.0 .and. itype(j).lt.0) then
          rr = 0.
          do d = 1, dim
            dx(d) = x(d,i) - x(d,j)
            rr = rr + dx(d)*dx(d)
          enddo
          rr = sqrt(rr)
          if (rr.lt.rr0) then
            f = ((rr0/rr)**p1 - (rr0/rr)**p2)/rr**2
            do d = 1, dim
              dvxdt(d, i) = dvxdt(d, i) + dd*dx(d)*f
            enddo
          endif
        endif
      enddo
      end
