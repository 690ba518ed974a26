c-----------------------------------------------------------------------
      subroutine sum_density(ntotal, hsml, mass, niac, pair_i, pair_j,
     &           w, itype, rho)
c-----------------------------------------------------------------------
c     Density by summation: rho_i = W(0,h_i)*m_i + sum_j m_j*W_ij,
c     divided by the kernel integral sum_j (m_j/rho_j)*W_ij (self term
c     included) when nor_density is set.  The kernel integral uses the
c     densities on entry, i.e. those of the previous step, and is
c     computed whether or not it is used, as in the original.
c
c     ntotal  number of particles                                 [in]
c     hsml    smoothing length                                    [in]
c     mass    particle masses                                     [in]
c     niac    number of interaction pairs                         [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     w       kernel for all interaction pairs                    [in]
c     itype   type of particles (not used)                        [in]
c     rho     density: old values in, new values out          [in/out]
c
c     The self term W(0,h_i) comes from kernel with r = 0.  The original
c     passed one array as both dx and dwdx; here they are two (hv, dhv),
c     which changes nothing since both are zero.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), itype(maxn)
      double precision hsml(maxn), mass(maxn), w(max_interaction),
     &     rho(maxn)
      integer i, j, k, d
      double precision selfdens, hv(dim), dhv(dim), r, wi(maxn)
      save wi

c     wi(maxn): integration of the kernel itself

      do d = 1, dim
        hv(d) = 0.e0
      enddo

c     Self density of each particle: Wii (Kernel for distance 0)
c     and take contribution of particle itself:

      r = 0.

c     Firstly calculate the integration of the kernel over the space

      do i = 1, ntotal
        call kernel(r, hv, hsml(i), selfdens, dhv)
        wi(i) = selfdens*mass(i)/rho(i)
      enddo

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        wi(i) = wi(i) + mass(j)/rho(j)*w(k)
        wi(j) = wi(j) + mass(i)/rho(i)*w(k)
      enddo

c     Secondly calculate the rho integration over the space

      do i = 1, ntotal
        call kernel(r, hv, hsml(i), selfdens, dhv)
        rho(i) = selfdens*mass(i)
      enddo

c     Calculate SPH sum for rho:

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        rho(i) = rho(i) + mass(j)*w(k)
        rho(j) = rho(j) + mass(i)*w(k)
      enddo

c     Thirdly, calculate the normalized rho, rho = sum(rho)/sum(w)

      if (nor_density) then
        do i = 1, ntotal
          rho(i) = rho(i)/wi(i)
        enddo
      endif
      end

c-----------------------------------------------------------------------
      subroutine con_density(ntotal, mass, niac, pair_i, pair_j, dwdx,
     &           vx, itype, x, rho, drhodt)
c-----------------------------------------------------------------------
c     Density change rate by the continuity equation:
c     drho_i/dt = sum_j m_j*(v_i - v_j).grad_i W_ij.
c
c     ntotal  number of particles                                 [in]
c     mass    particle masses                                     [in]
c     niac    number of interaction pairs                         [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     dwdx    derivation of kernel for all interaction pairs      [in]
c     vx      velocities of all particles                         [in]
c     itype   type of particles (not used)                        [in]
c     x       coordinates of all particles (not used)             [in]
c     rho     density (not used)                                  [in]
c     drhodt  density change rate of each particle               [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), itype(maxn)
      double precision mass(maxn), dwdx(dim, max_interaction),
     &     vx(dim,maxn), x(dim,maxn), rho(maxn), drhodt(maxn)
      integer i, j, k, d
      double precision vcc, dvx(dim)

      do i = 1, ntotal
        drhodt(i) = 0.
      enddo

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        do d = 1, dim
          dvx(d) = vx(d,i) - vx(d,j)
        enddo
        vcc = 0.e0
        do d = 1, dim
          vcc = vcc + dvx(d)*dwdx(d,k)
        enddo
        drhodt(i) = drhodt(i) + mass(j)*vcc
        drhodt(j) = drhodt(j) + mass(i)*vcc
      enddo
      end
