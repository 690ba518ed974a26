c-----------------------------------------------------------------------
c     The cavity's wall treatment beyond the book's (our addition, for
c     the accuracy study's search for what keeps the cavity from
c     converging).  Each routine is reached through one hook of a book
c     routine and does nothing unless its PARAMETER of param.inc asks
c     for it, so that the book scenes keep every byte:
c
c     virt_rows(ntotal, nvirt, ...)       virt_part: wall_rows - 1
c                                          more rows of virtual
c                                          particles outside the walls
c     wall_slip(ntotal, nvirt, x, vx, niac, pair_i, pair_j, w)
c                                          single_step, after the
c                                          search: wall_mirror, the
c                                          no-slip velocities of the
c                                          virtual particles
c     wall_strength(dd)                    ext_force: wall_d_scaled,
c                                          the wall force's D follows
c                                          the spacing
c-----------------------------------------------------------------------
      subroutine virt_rows(ntotal, nvirt, hsml, mass, x, vx, rho, u, p,
     &           itype)
c-----------------------------------------------------------------------
c     Append wall_rows - 1 rows of virtual particles to the book's one
c     row per wall, after virt_part has made that row (arguments as
c     for virt_part; nvirt and the arrays beyond it are in/out).
c
c     Row k (k = 1 .. wall_rows-1) lies k*dx/2 beyond the wall, at the
c     book's spacing dx/2 along it, each row closing the box: the lid's
c     and the bottom's rows reach k*dx/2 past the side walls (2n+1+2k
c     particles each), the side walls' rows fill the height between
c     them (2n-1+2k).  The lid's rows move with the lid.  The kernel of
c     a fluid particle of the first row (dx/2 inside the wall, support
c     2h = 2dx) reaches 1.5 dx beyond the wall, where the book's one
c     row leaves it empty; the rows at dx/2 and dx out fill that
c     support up to the last half spacing.  An added particle has the
c     book's wall particle's density, pressure, energy, type and h, and
c     the mass of its own (dx/2)**2 area, rho*dx**2/4, so that the rows
c     behind the wall have the fluid's density.  (Copies of the book's
c     row, mass rho*dx**2 at spacing dx/2, weigh four times the fluid
c     per area: with them the 40 x 40 cavity stops at step 26 with
c     three rows.)
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, nvirt, itype(maxn)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), u(maxn), p(maxn)
      integer k, i, mp, nadd, nrows, first, j
      double precision xl, dx, o, v_inf, pos(2), vel(2)
      character*160 msg

c     nrows is a variable, so that no DO loop has constant bounds that
c     the book's wall_rows = 1 would make empty (a compiler warning).
      nrows = wall_rows
      if (nrows.le.1) return
      if (dim.ne.2) call run_fail('wall rows are generated for dim = 2')
      call cavity_size(mp, xl)
      dx = xl/mp
c     The book's lid speed, written as virt_part writes it.
      v_inf = 1.e-3
c     The rows added: per row k, 2*(2n+1+2k) + 2*(2n-1+2k) = 8n + 8k.
      nadd = 0
      do k = 1, nrows-1
        nadd = nadd + 8*mp + 8*k
      enddo
      if (ntotal+nvirt+nadd.gt.maxn) then
        write(msg,'(a,i0,a,i0,a,i0)') 'wall_rows = ', wall_rows,
     &    ': real and virtual particles need ', ntotal+nvirt+nadd,
     &    ', over maxn = ', maxn
        call run_fail(msg)
      endif

      first = ntotal + nvirt + 1
      do k = 1, nrows-1
        o = k*dx/2
c       The lid's row k, moving with the lid.
        do i = 1, 2*mp+1+2*k
          nvirt = nvirt + 1
          pos(1) = -o + (i-1)*dx/2
          pos(2) = xl + o
          vel(1) = v_inf
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo
c       The bottom's row k.
        do i = 1, 2*mp+1+2*k
          nvirt = nvirt + 1
          pos(1) = -o + (i-1)*dx/2
          pos(2) = -o
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo
c       The left wall's row k, between the bottom's and the lid's.
        do i = 1, 2*mp-1+2*k
          nvirt = nvirt + 1
          pos(1) = -o
          pos(2) = -o + i*dx/2
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo
c       The right wall's row k.
        do i = 1, 2*mp-1+2*k
          nvirt = nvirt + 1
          pos(1) = xl + o
          pos(2) = -o + i*dx/2
          vel(1) = 0.
          vel(2) = 0.
          call virt_put(ntotal+nvirt, pos, vel, x, vx)
        enddo
      enddo
      do j = first, ntotal + nvirt
        rho(j) = rho(ntotal+1)
        mass(j) = rho(j)*dx*dx/4
        p(j) = p(ntotal+1)
        u(j) = u(ntotal+1)
        itype(j) = itype(ntotal+1)
        hsml(j) = hsml(ntotal+1)
      enddo
      end

c-----------------------------------------------------------------------
      subroutine wall_slip(ntotal, nvirt, x, vx, niac, pair_i, pair_j,
     &           w)
c-----------------------------------------------------------------------
c     No-slip velocities of the virtual particles (wall_mirror), set
c     after the search and before the forces that read them (viscous
c     stress, XSPH).
c
c     ntotal  number of real particles                            [in]
c     nvirt   number of virtual particles                         [in]
c     x       positions of all particles                          [in]
c     vx      velocities; those of the virtual ones are set   [in/out]
c     niac, pair_i, pair_j, w  the pairs and their kernel values  [in]
c
c     Morris-style extrapolation (Morris, Fox and Zhu 1997), per
c     virtual particle: a virtual particle at the distance d beyond its
c     wall takes the tangential velocity
c         v = v_w - beta*(vf - v_w),   beta = min(d/df, 1.5),
c     vf the Shepard (kernel-weighted) mean tangential velocity of its
c     fluid partners and df their mean distance inside the wall, with
c     the same weights; its normal velocity is 0, the wall's.  This is
c     the fluid's near-wall profile extrapolated linearly through the
c     wall velocity, which is exact for the linear shear profile at any
c     distance d.  A particle on the wall (d = 0, the book's row) keeps
c     the wall velocity, which is what no-slip asks of a point on the
c     wall; "the opposite of the fluid's velocity" (v = 2 v_w - vf) is
c     the special case d = df, and would overstate the shear for the
c     rows closer to the wall than the fluid.  The cap 1.5 is Morris's
c     (beta_max), for a fluid particle pressed close to the wall.
c
c     The wall of a virtual particle is the one it lies furthest beyond
c     (the lid and the bottom when equal, as the book's corners belong
c     to them); the lid moves at 1e-3 m/s along x, the others rest.
c     The normal velocity is not mirrored: the wall force and the
c     pressure keep the fluid out, as in the book.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, nvirt, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision x(dim,maxn), vx(dim,maxn), w(max_interaction)
      integer i, j, k, mp, iv, ir, d, m
      integer iwall(maxn)
      double precision sw(maxn), sv(maxn), sd(maxn)
      save iwall, sw, sv, sd
      double precision xl, dout(4), beta, vw, vf, df, dist_in, v_t,
     &     xy(2), vv(2)

      if (.not.wall_mirror) return
      if (dim.ne.2) call run_fail('wall_mirror needs dim = 2')
      call cavity_size(mp, xl)

c     xy and vv carry the two components, so that no constant index 2
c     appears for the 1-D builds that compile this too (as virt_part).
c     Each virtual particle's wall: 1 lid, 2 bottom, 3 left, 4 right.
      do iv = ntotal+1, ntotal+nvirt
        call wall_xy(iv, x, xy)
        dout(1) = xy(2) - xl
        dout(2) = -xy(2)
        dout(3) = -xy(1)
        dout(4) = xy(1) - xl
        iwall(iv) = 1
        do m = 2, 4
          if (dout(m).gt.dout(iwall(iv))) iwall(iv) = m
        enddo
        sw(iv) = 0.d0
        sv(iv) = 0.d0
        sd(iv) = 0.d0
      enddo

c     Shepard sums over the fluid partners of each virtual particle.
      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        iv = 0
        ir = 0
        if (i.gt.ntotal .and. j.le.ntotal) then
          iv = i
          ir = j
        else if (j.gt.ntotal .and. i.le.ntotal) then
          iv = j
          ir = i
        endif
        if (iv.ne.0) then
          m = iwall(iv)
          call wall_xy(ir, x, xy)
          call wall_xy(ir, vx, vv)
          if (m.eq.1) then
            dist_in = xl - xy(2)
            v_t = vv(1)
          else if (m.eq.2) then
            dist_in = xy(2)
            v_t = vv(1)
          else if (m.eq.3) then
            dist_in = xy(1)
            v_t = vv(2)
          else
            dist_in = xl - xy(1)
            v_t = vv(2)
          endif
          sw(iv) = sw(iv) + w(k)
          sv(iv) = sv(iv) + w(k)*v_t
          sd(iv) = sd(iv) + w(k)*dist_in
        endif
      enddo

      do iv = ntotal+1, ntotal+nvirt
        m = iwall(iv)
        vw = 0.d0
        if (m.eq.1) vw = dble(1.e-3)
        call wall_xy(iv, x, xy)
        if (m.eq.1) then
          dout(1) = xy(2) - xl
        else if (m.eq.2) then
          dout(1) = -xy(2)
        else if (m.eq.3) then
          dout(1) = -xy(1)
        else
          dout(1) = xy(1) - xl
        endif
        v_t = vw
c       Beyond the wall, with fluid partners that lie inside it.
        if (dout(1).gt.0.d0 .and. sw(iv).gt.0.d0) then
          vf = sv(iv)/sw(iv)
          df = sd(iv)/sw(iv)
          if (df.gt.0.d0) then
            beta = min(dout(1)/df, 1.5d0)
            v_t = vw - beta*(vf - vw)
          endif
        endif
        vv(1) = 0.d0
        vv(2) = 0.d0
        if (m.le.2) then
          vv(1) = v_t
        else
          vv(2) = v_t
        endif
        do d = 1, dim
          vx(d,iv) = vv(d)
        enddo
      enddo
      end

c-----------------------------------------------------------------------
      subroutine wall_xy(i, a, xy)
c-----------------------------------------------------------------------
c     The two components of column i of a (positions or velocities),
c     0 beyond dim.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer i
      double precision a(dim,maxn), xy(2)
      integer d

      xy(1) = 0.d0
      xy(2) = 0.d0
      do d = 1, min(dim, 2)
        xy(d) = a(d,i)
      enddo
      end

c-----------------------------------------------------------------------
      subroutine wall_strength(dd)
c-----------------------------------------------------------------------
c     dd  strength D of the wall force: the book's 1e-2 in, times
c         dx/2.5e-5 (the spacing over the book's) with
c         wall_d_scaled out                                    [in/out]
c
c     ext_force's acceleration is a = (D/r)*phi(r0/r) along the line to
c     the wall particle.  With r0 following the spacing (wall_r0) and D
c     fixed, a at a given r/r0 grows as 1/dx: twice the book's at 80
c     per side, three times at 120.  D proportional to dx keeps a(r/r0)
c     the book's at every resolution.  The factor is written as
c     (xl/1e-3)*(40/n) with cavity_size's single-precision 1e-3, so
c     that the book's 40 per side gives exactly 1.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      double precision dd, xl
      integer mp

      if (.not.wall_d_scaled) return
      call cavity_size(mp, xl)
      dd = dd*(xl/1.e-3)*(40.d0/dble(mp))
      end
