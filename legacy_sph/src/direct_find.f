c-----------------------------------------------------------------------
      subroutine direct_find(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     All-pairs neighbour search (nnps = 1), O(ntotal**2).  A pair (i,j),
c     i < j, is accepted when |x_i - x_j| < scale_k*(h_i + h_j)/2
c     (strict), scale_k = 2 for the cubic spline and 3 for the other
c     kernels.  Pairs come in the order i ascending, then j ascending.
c
c     itimestep current time step number (statistics only)        [in]
c     ntotal    number of particles (real and virtual)            [in]
c     hsml      smoothing lengths                                 [in]
c     x         coordinates of all particles                      [in]
c     niac      number of interaction pairs                      [out]
c     pair_i    first particle of each pair (the smaller index)  [out]
c     pair_j    second particle of each pair                     [out]
c     w         kernel value of each pair, with the mean h       [out]
c     dwdx      gradient of the kernel with respect to x_i,
c               taken with x_i - x_j                             [out]
c     countiac  number of pairs of each particle                 [out]
c
c     This file includes nothing but param.inc, because a drop-in
c     replacement must compile against a user's param.inc alone; the
c     statistics therefore follow param.inc's print_step.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml(maxn), x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)
      integer i, j, d, sumiac, maxiac, miniac, noiac, maxp, minp,
     &     scale_k
      double precision dxiac(dim), driac, r, mhsml, tdwdx(dim)

c     Smoothing kernel function
c     skf = 1, cubic spline kernel by W4 - Spline (Monaghan 1985)
c         = 2, Gauss kernel   (Gingold and Monaghan 1981)
c         = 3, Quintic kernel (Morris 1997)

      if (skf.eq.1) then
        scale_k = 2
      else if (skf.eq.2) then
        scale_k = 3
      else if (skf.eq.3) then
        scale_k = 3
      endif

      do i = 1, ntotal
        countiac(i) = 0
      enddo

      niac = 0

      do i = 1, ntotal-1
        do j = i+1, ntotal
          driac = 0.0
          do d = 1, dim
            dxiac(d) = x(d,i) - x(d,j)
            driac = driac + dxiac(d)*dxiac(d)
          enddo
          mhsml = (hsml(i)+hsml(j))/2.
          if (sqrt(driac).lt.scale_k*mhsml) then
            if (niac.lt.max_interaction) then

c             Neighboring pair list, and totalinteraction number and
c             the interaction number for each particle

              niac = niac + 1
              pair_i(niac) = i
              pair_j(niac) = j
              r = sqrt(driac)
              countiac(i) = countiac(i) + 1
              countiac(j) = countiac(j) + 1

c             Kernel and derivations of kernel

              call kernel(r, dxiac, mhsml, w(niac), tdwdx)
              do d = 1, dim
                dwdx(d,niac) = tdwdx(d)
              enddo
            else
              print *,' >>> ERROR <<< : Too many interactions'
              stop
            endif
          endif
        enddo
      enddo

c     Statistics for the interaction

      sumiac = 0
      maxiac = 0
      miniac = 1000
      noiac  = 0
      maxp = 0
      minp = 0
      do i = 1, ntotal
        sumiac = sumiac + countiac(i)
        if (countiac(i).gt.maxiac) then
          maxiac = countiac(i)
          maxp = i
        endif
        if (countiac(i).lt.miniac) then
          miniac = countiac(i)
          minp = i
        endif
        if (countiac(i).eq.0) noiac = noiac + 1
      enddo

      if (mod(itimestep,print_step).eq.0) then
        if (int_stat) then
          print *,' >> Statistics: interactions per particle:'
          print *,'**** Particle:',maxp, ' maximal interactions:',maxiac
          print *,'**** Particle:',minp, ' minimal interactions:',miniac
          print *,'**** Average :',real(sumiac)/real(ntotal)
          print *,'**** Total pairs : ',niac
          print *,'**** Particles with no interactions:',noiac
        endif
      endif
      end
