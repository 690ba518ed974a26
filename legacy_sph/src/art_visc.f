c-----------------------------------------------------------------------
      subroutine art_visc(ntotal, hsml, mass, x, vx, niac, rho, c,
     &           pair_i, pair_j, w, dwdx, dvxdt, dedt)
c-----------------------------------------------------------------------
c     Artificial viscosity of Monaghan (1989): for approaching pairs
c     (v_ij.x_ij < 0), Pi_ij = (beta*mu_ij - alpha*c_ij)*mu_ij/rho_ij
c     with mu_ij = h_ij*v_ij.x_ij/(r_ij**2 + (etq*h_ij)**2), pair means
c     h_ij, c_ij, rho_ij; dv_i/dt = -sum_j m_j Pi_ij grad_i W_ij and
c     de_i/dt = 1/2 sum_j m_j Pi_ij v_ij.grad_i W_ij.
c
c     ntotal  number of particles                                 [in]
c     hsml    smoothing length                                    [in]
c     mass    particle masses                                     [in]
c     x       coordinates of all particles                        [in]
c     vx      velocities of all particles                         [in]
c     niac    number of interaction pairs                         [in]
c     rho     density                                             [in]
c     c       sound speed (from int_force)                        [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     w       kernel for all interaction pairs (not used)         [in]
c     dwdx    derivative of kernel with respect to x, y and z     [in]
c     dvxdt   acceleration with respect to x, y and z            [out]
c     dedt    change of specific internal energy                 [out]
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision hsml(maxn), mass(maxn), x(dim,maxn),
     &     vx(dim,maxn), rho(maxn), c(maxn), w(max_interaction),
     &     dwdx(dim,max_interaction), dvxdt(dim,maxn), dedt(maxn)
      integer i, j, k, d
      double precision dx, dvx(dim), alpha, beta, etq, piv, muv, vr,
     &     rr, h, mc, mrho, mhsml

c     Parameter for the artificial viscosity:
c     shear viscosity alpha, bulk viscosity beta, and etq to avoid
c     singularities

      alpha = 1.e0
      beta = 1.e0
      etq = 0.1e0

      do i = 1, ntotal
        do d = 1, dim
          dvxdt(d,i) = 0.e0
        enddo
        dedt(i) = 0.e0
      enddo

c     Calculate SPH sum for artificial viscosity

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        mhsml = (hsml(i)+hsml(j))/2.
        vr = 0.e0
        rr = 0.e0
        do d = 1, dim
          dvx(d) = vx(d,i) - vx(d,j)
          dx = x(d,i) - x(d,j)
          vr = vr + dvx(d)*dx
          rr = rr + dx*dx
        enddo

c       Artificial viscous force only if v_ij * r_ij < 0

        if (vr.lt.0.e0) then

c         Calculate muv_ij = hsml v_ij * r_ij / ( r_ij^2 + hsml^2 etq^2 )

          muv = mhsml*vr/(rr + mhsml*mhsml*etq*etq)

c         Calculate PIv_ij = (-alpha muv_ij c_ij + beta muv_ij^2) / rho_ij

          mc = 0.5e0*(c(i) + c(j))
          mrho = 0.5e0*(rho(i) + rho(j))
          piv = (beta*muv - alpha*mc)*muv/mrho

c         Calculate SPH sum for artificial viscous force

          do d = 1, dim
            h = -piv*dwdx(d,k)
            dvxdt(d,i) = dvxdt(d,i) + mass(j)*h
            dvxdt(d,j) = dvxdt(d,j) - mass(i)*h
            dedt(i) = dedt(i) - mass(j)*dvx(d)*h
            dedt(j) = dedt(j) - mass(i)*dvx(d)*h
          enddo
        endif
      enddo

c     Change of specific internal energy:

      do i = 1, ntotal
        dedt(i) = 0.5e0*dedt(i)
      enddo
      end
