c-----------------------------------------------------------------------
      subroutine link_list(itimestep, ntotal, hsml, x, niac, pair_i,
     &           pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     Neighbour search with a sorting grid and linked lists (nnps = 2),
c     for one smoothing length hsml shared by every particle (the
c     caller passes hsml(1)).  A pair (i,j), i < j, is accepted when
c     |x_i - x_j| < scale_k*hsml (strict).  Pair order: i ascending; for
c     each i the cells in (z, y, x) order with x fastest; within a cell
c     j descending.
c
c     itimestep current time step number (statistics only)        [in]
c     ntotal    number of particles (real and virtual)            [in]
c     hsml      smoothing length, one for all particles           [in]
c     x         coordinates of all particles                      [in]
c     niac      number of interaction pairs                      [out]
c     pair_i    first particle of each pair (the smaller index)  [out]
c     pair_j    second particle of each pair                     [out]
c     w         kernel value of each pair                        [out]
c     dwdx      gradient of the kernel with respect to x_i,
c               taken with x_i - x_j                             [out]
c     countiac  number of pairs of each particle                 [out]
c
c     The grid (init_grid) spans the scene's limits of geom.inc, and its
c     cell reach counts scale_k*hsml, so no pair is missed; both differ
c     from the original (see legacy_sph/README.md).  The statistics
c     follow param.inc's print_step, as in direct_find.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml, x(dim,maxn), w(max_interaction),
     &     dwdx(dim,max_interaction)
      integer i, j, d, scale_k, sumiac, maxiac, noiac, miniac, maxp,
     &     minp
      integer grid(maxngx,maxngy,maxngz), xgcell(3,maxn),
     &     gcell(3), xcell, ycell, zcell, celldata(maxn), minxcell(3),
     &     maxxcell(3), dnxgcell(dim), dpxgcell(dim), ngridx(dim),
     &     ghsmlx(dim)
      double precision mingridx(dim), maxgridx(dim), dgeomx(dim),
     &     dxiac(dim), driac, r, tdwdx(dim)
      save grid, xgcell, celldata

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

c     Initialize grid

      call init_grid(ntotal, hsml, grid, ngridx, ghsmlx, maxgridx,
     &     mingridx, dgeomx)

c     Position particles on grid and create linked list: each cell's
c     head is its last particle, so every chain runs in descending index
c     and ends with 0 (init_grid empties the cells).

      do i = 1, ntotal
        call grid_geom(i, x(1,i), ngridx, maxgridx, mingridx, dgeomx,
     &       gcell)
        do d = 1, dim
          xgcell(d,i) = gcell(d)
        enddo
        celldata(i) = grid(gcell(1),gcell(2),gcell(3))
        grid(gcell(1),gcell(2),gcell(3)) = i
      enddo

c     Determine interaction parameters:

      niac = 0
      do i = 1, ntotal-1

c       Determine range of grid to go through:

        do d = 1, 3
          minxcell(d) = 1
          maxxcell(d) = 1
        enddo
        do d = 1, dim
          dnxgcell(d) = xgcell(d,i) - ghsmlx(d)
          dpxgcell(d) = xgcell(d,i) + ghsmlx(d)
          minxcell(d) = max(dnxgcell(d),1)
          maxxcell(d) = min(dpxgcell(d),ngridx(d))
        enddo

c       Search grid:

        do zcell = minxcell(3), maxxcell(3)
          do ycell = minxcell(2), maxxcell(2)
            do xcell = minxcell(1), maxxcell(1)
              j = grid(xcell,ycell,zcell)
1             if (j.gt.i) then
                driac = 0.0
                do d = 1, dim
                  dxiac(d) = x(d,i) - x(d,j)
                  driac = driac + dxiac(d)*dxiac(d)
                enddo
                if (sqrt(driac).lt.scale_k*hsml) then
                  if (niac.lt.max_interaction) then

c                   Neighboring pair list, and totalinteraction number
c                   and the interaction number for each particle

                    niac = niac + 1
                    pair_i(niac) = i
                    pair_j(niac) = j
                    r = sqrt(driac)
                    countiac(i) = countiac(i) + 1
                    countiac(j) = countiac(j) + 1

c                   Kernel and derivations of kernel

                    call kernel(r, dxiac, hsml, w(niac), tdwdx)
                    do d = 1, dim
                      dwdx(d,niac) = tdwdx(d)
                    enddo
                  else
                    print *,' >>> Error <<< : too many interactions'
                    stop
                  endif
                endif
                j = celldata(j)
                goto 1
              endif
            enddo
          enddo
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
