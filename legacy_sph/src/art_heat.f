c-----------------------------------------------------------------------
      subroutine art_heat(ntotal, hsml, mass, x, vx, niac, rho, u, c,
     &           pair_i, pair_j, w, dwdx, dedt)
c-----------------------------------------------------------------------
c     Artificial heat conduction (Fulk 1994, as in Liu & Liu):
c     q_i = g1*h_i*c_i + g2*h_i**2*(|div v_i| - div v_i), and
c     de_i/dt = 2 sum_j m_j q_ij/(rho_ij*(r_ij**2 + 0.01*h_ij**2))
c               * (x_ij.grad_i W_ij) * (u_i - u_j).
c
c     ntotal  number of particles                                 [in]
c     hsml    smoothing length                                    [in]
c     mass    particle masses                                     [in]
c     x       coordinates of all particles                        [in]
c     vx      velocities of all particles                         [in]
c     niac    number of interaction pairs                         [in]
c     rho     density                                             [in]
c     u       specific internal energy                            [in]
c     c       sound speed                                         [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     w       kernel for all interaction pairs (not used)         [in]
c     dwdx    derivative of kernel with respect to x, y and z     [in]
c     dedt    produced artificial heat                           [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), u(maxn), c(maxn),
     &     w(max_interaction), dwdx(dim,max_interaction), dedt(maxn)
      integer i, j, k, d
      double precision dx, dvx(dim), vcc(maxn), hvcc, rr, rdwdx, mhsml,
     &     mrho, mui, muj, muij, h, g1, g2
      save vcc

c     Parameter for the artificial heat conduction:

      g1 = 0.1
      g2 = 1.0

      do i = 1, ntotal
        vcc(i) = 0.e0
        dedt(i) = 0.e0
      enddo

c     Velocity divergence of each particle:

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        do d = 1, dim
          dvx(d) = vx(d,j) - vx(d,i)
        enddo
        hvcc = 0.e0
        do d = 1, dim
          hvcc = hvcc + dvx(d)*dwdx(d,k)
        enddo
        vcc(i) = vcc(i) + mass(j)/rho(j)*hvcc
        vcc(j) = vcc(j) + mass(i)/rho(i)*hvcc
      enddo

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        mhsml = (hsml(i)+hsml(j))/2.
        mrho = 0.5e0*(rho(i) + rho(j))
        rr = 0.e0
        rdwdx = 0.e0
        do d = 1, dim
          dx = x(d,i) - x(d,j)
          rr = rr + dx*dx
          rdwdx = rdwdx + dx*dwdx(d,k)
        enddo
        mui = g1*hsml(i)*c(i) + g2*hsml(i)**2*(abs(vcc(i))-vcc(i))
        muj = g1*hsml(j)*c(j) + g2*hsml(j)**2*(abs(vcc(j))-vcc(j))
        muij = 0.5*(mui+muj)
        h = muij/(mrho*(rr+0.01*mhsml**2))*rdwdx
        dedt(i) = dedt(i) + mass(j)*h*(u(i)-u(j))
        dedt(j) = dedt(j) + mass(i)*h*(u(j)-u(i))
      enddo

      do i = 1, ntotal
        dedt(i) = 2.0e0*dedt(i)
      enddo
      end
