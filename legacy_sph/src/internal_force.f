c-----------------------------------------------------------------------
      subroutine int_force(itimestep, dt, ntotal, hsml, mass, vx, niac,
     &           rho, eta, pair_i, pair_j, dwdx, u, itype, x, t, c, p,
     &           dvxdt, tdsdt, dedt)
c-----------------------------------------------------------------------
c     Internal forces: the pressure gradient and the viscous stress in
c     the momentum equation, the work they do in the energy equation,
c     the viscous entropy production, and the equations of state.
c
c     itimestep current time step number (not used)               [in]
c     dt        time step (not used)                              [in]
c     ntotal    number of particles                               [in]
c     hsml      smoothing length (not used)                       [in]
c     mass      particle masses                                   [in]
c     vx        velocities of all particles                       [in]
c     niac      number of interaction pairs                       [in]
c     rho       density                                           [in]
c     eta       dynamic viscosity                                 [in]
c     pair_i    list of first partner of interaction pair         [in]
c     pair_j    list of second partner of interaction pair        [in]
c     dwdx      derivative of kernel with respect to x, y and z   [in]
c     u         particle internal energy                          [in]
c     itype     type of particle                                  [in]
c     x         coordinates of all particles (not used)           [in]
c     t         temperature (not used)                        [in/out]
c     c         particle sound speed                             [out]
c     p         particle pressure                                [out]
c     dvxdt     acceleration with respect to x, y and z          [out]
c     tdsdt     production of viscous entropy                    [out]
c     dedt      change of specific internal energy               [out]
c
c     With visc, the shear strain rate tensor T_ab of each particle is
c     the SPH estimate of dv_a/dx_b + dv_b/dx_a - 2/3 delta_ab div v.
c     The velocity divergence vcc is computed but never used, as in the
c     original.  The gradient and velocity difference of a pair are
c     copied into 3-vectors g, dvx so that the branches of the other
c     dimensions carry no constant index beyond dim.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), itype(maxn)
      double precision dt, hsml(maxn), mass(maxn), vx(dim,maxn),
     &     rho(maxn), eta(maxn), dwdx(dim,max_interaction), u(maxn),
     &     x(dim,maxn), t(maxn), c(maxn), p(maxn), dvxdt(dim,maxn),
     &     tdsdt(maxn), dedt(maxn)
      integer i, j, k, d
      double precision dvx(3), g(3), txx(maxn), tyy(maxn), tzz(maxn),
     &     txy(maxn), txz(maxn), tyz(maxn), vcc(maxn), hxx, hyy, hzz,
     &     hxy, hxz, hyz, h, hvcc, he, rhoij, ri2, rj2
      save txx, tyy, tzz, txy, txz, tyz, vcc

c     Initialization of shear tensor, velocity divergence,
c     viscous energy, internal energy, acceleration

      do i = 1, ntotal
        txx(i) = 0.e0
        tyy(i) = 0.e0
        tzz(i) = 0.e0
        txy(i) = 0.e0
        txz(i) = 0.e0
        tyz(i) = 0.e0
        vcc(i) = 0.e0
        tdsdt(i) = 0.e0
        dedt(i) = 0.e0
        do d = 1, dim
          dvxdt(d,i) = 0.e0
        enddo
      enddo

c     Calculate SPH sum for shear tensor Tab = va,b + vb,a - 2/3 delta_ab vc,c

      if (visc) then
        do k = 1, niac
          i = pair_i(k)
          j = pair_j(k)
          do d = 1, 3
            dvx(d) = 0.e0
            g(d) = 0.e0
          enddo
          do d = 1, dim
            dvx(d) = vx(d,j) - vx(d,i)
            g(d) = dwdx(d,k)
          enddo
          hxx = 0.e0
          hyy = 0.e0
          hzz = 0.e0
          hxy = 0.e0
          hxz = 0.e0
          hyz = 0.e0
          if (dim.eq.1) then
            hxx = 2.e0*dvx(1)*g(1)
          else if (dim.eq.2) then
            hxx = 2.e0*dvx(1)*g(1) - dvx(2)*g(2)
            hxy = dvx(1)*g(2) + dvx(2)*g(1)
            hyy = 2.e0*dvx(2)*g(2) - dvx(1)*g(1)
          else if (dim.eq.3) then
            hxx = 2.e0*dvx(1)*g(1) - dvx(2)*g(2) - dvx(3)*g(3)
            hxy = dvx(1)*g(2) + dvx(2)*g(1)
            hxz = dvx(1)*g(3) + dvx(3)*g(1)
            hyy = 2.e0*dvx(2)*g(2) - dvx(1)*g(1) - dvx(3)*g(3)
            hyz = dvx(2)*g(3) + dvx(3)*g(2)
            hzz = 2.e0*dvx(3)*g(3) - dvx(1)*g(1) - dvx(2)*g(2)
          endif
          hxx = 2.e0/3.e0*hxx
          hyy = 2.e0/3.e0*hyy
          hzz = 2.e0/3.e0*hzz
          if (dim.eq.1) then
            txx(i) = txx(i) + mass(j)/rho(j)*hxx
            txx(j) = txx(j) + mass(i)/rho(i)*hxx
          else if (dim.eq.2) then
            txx(i) = txx(i) + mass(j)/rho(j)*hxx
            txx(j) = txx(j) + mass(i)/rho(i)*hxx
            txy(i) = txy(i) + mass(j)/rho(j)*hxy
            txy(j) = txy(j) + mass(i)/rho(i)*hxy
            tyy(i) = tyy(i) + mass(j)/rho(j)*hyy
            tyy(j) = tyy(j) + mass(i)/rho(i)*hyy
          else if (dim.eq.3) then
            txx(i) = txx(i) + mass(j)/rho(j)*hxx
            txx(j) = txx(j) + mass(i)/rho(i)*hxx
            txy(i) = txy(i) + mass(j)/rho(j)*hxy
            txy(j) = txy(j) + mass(i)/rho(i)*hxy
            txz(i) = txz(i) + mass(j)/rho(j)*hxz
            txz(j) = txz(j) + mass(i)/rho(i)*hxz
            tyy(i) = tyy(i) + mass(j)/rho(j)*hyy
            tyy(j) = tyy(j) + mass(i)/rho(i)*hyy
            tyz(i) = tyz(i) + mass(j)/rho(j)*hyz
            tyz(j) = tyz(j) + mass(i)/rho(i)*hyz
            tzz(i) = tzz(i) + mass(j)/rho(j)*hzz
            tzz(j) = tzz(j) + mass(i)/rho(i)*hzz
          endif

c         Calculate SPH sum for vc, c = dx/dt

          hvcc = 0.e0
          do d = 1, dim
            hvcc = hvcc + dvx(d)*g(d)
          enddo
          vcc(i) = vcc(i) + mass(j)/rho(j)*hvcc
          vcc(j) = vcc(j) + mass(i)/rho(i)*hvcc
        enddo
      endif

      do i = 1, ntotal

c       Viscous entropy Tds/dt = 1/2 eta/rho Tab Tab

        if (visc) then
          if (dim.eq.1) then
            tdsdt(i) = txx(i)*txx(i)
          else if (dim.eq.2) then
            tdsdt(i) = txx(i)*txx(i) + 2.e0*txy(i)*txy(i)
     &               + tyy(i)*tyy(i)
          else if (dim.eq.3) then
            tdsdt(i) = txx(i)*txx(i) + 2.e0*txy(i)*txy(i)
     &               + 2.e0*txz(i)*txz(i)
     &               + tyy(i)*tyy(i) + 2.e0*tyz(i)*tyz(i)
     &               + tzz(i)*tzz(i)
          endif
          tdsdt(i) = 0.5e0*eta(i)/rho(i)*tdsdt(i)
        endif

c       Pressure from equation of state

        if (abs(itype(i)).eq.1) then
          call p_gas(rho(i), u(i), p(i), c(i))
        else if (abs(itype(i)).eq.2) then
          call p_art_water(rho(i), p(i), c(i))
        endif

      enddo

c     Calculate SPH sum for pressure force -p,a/rho
c     and viscous force (eta Tab),b/rho
c     and the internal energy change de/dt due to -p/rho vc,c

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        he = 0.e0
        do d = 1, 3
          g(d) = 0.e0
        enddo
        do d = 1, dim
          g(d) = dwdx(d,k)
        enddo

c       For SPH algorithm 1

        if (pa_sph.eq.1) then
          rhoij = 1.e0/(rho(i)*rho(j))
          do d = 1, dim

c           Pressure part

            h = -(p(i) + p(j))*g(d)
            he = he + (vx(d,j) - vx(d,i))*h

c           Viscous force

            if (visc) then
              if (d.eq.1) then
                h = h + (eta(i)*txx(i) + eta(j)*txx(j))*g(1)
                if (dim.ge.2) then
                  h = h + (eta(i)*txy(i) + eta(j)*txy(j))*g(2)
                  if (dim.eq.3) then
                    h = h + (eta(i)*txz(i) + eta(j)*txz(j))*g(3)
                  endif
                endif
              else if (d.eq.2) then
                h = h + (eta(i)*txy(i) + eta(j)*txy(j))*g(1)
     &                + (eta(i)*tyy(i) + eta(j)*tyy(j))*g(2)
                if (dim.eq.3) then
                  h = h + (eta(i)*tyz(i) + eta(j)*tyz(j))*g(3)
                endif
              else if (d.eq.3) then
                h = h + (eta(i)*txz(i) + eta(j)*txz(j))*g(1)
     &                + (eta(i)*tyz(i) + eta(j)*tyz(j))*g(2)
     &                + (eta(i)*tzz(i) + eta(j)*tzz(j))*g(3)
              endif
            endif
            h = h*rhoij
            dvxdt(d,i) = dvxdt(d,i) + mass(j)*h
            dvxdt(d,j) = dvxdt(d,j) - mass(i)*h
          enddo
          he = he*rhoij
          dedt(i) = dedt(i) + mass(j)*he
          dedt(j) = dedt(j) + mass(i)*he

c       For SPH algorithm 2

        else if (pa_sph.eq.2) then
          ri2 = rho(i)**2
          rj2 = rho(j)**2
          do d = 1, dim
            h = -(p(i)/ri2 + p(j)/rj2)*g(d)
            he = he + (vx(d,j) - vx(d,i))*h

            if (visc) then
              if (d.eq.1) then
                h = h + (eta(i)*txx(i)/ri2 + eta(j)*txx(j)/rj2)*g(1)
                if (dim.ge.2) then
                  h = h + (eta(i)*txy(i)/ri2 + eta(j)*txy(j)/rj2)*g(2)
                  if (dim.eq.3) then
                    h = h + (eta(i)*txz(i)/ri2 + eta(j)*txz(j)/rj2)
     &                      *g(3)
                  endif
                endif
              else if (d.eq.2) then
                h = h + (eta(i)*txy(i)/ri2 + eta(j)*txy(j)/rj2)*g(1)
     &                + (eta(i)*tyy(i)/ri2 + eta(j)*tyy(j)/rj2)*g(2)
                if (dim.eq.3) then
                  h = h + (eta(i)*tyz(i)/ri2 + eta(j)*tyz(j)/rj2)*g(3)
                endif
              else if (d.eq.3) then
                h = h + (eta(i)*txz(i)/ri2 + eta(j)*txz(j)/rj2)*g(1)
     &                + (eta(i)*tyz(i)/ri2 + eta(j)*tyz(j)/rj2)*g(2)
     &                + (eta(i)*tzz(i)/ri2 + eta(j)*tzz(j)/rj2)*g(3)
              endif
            endif
            dvxdt(d,i) = dvxdt(d,i) + mass(j)*h
            dvxdt(d,j) = dvxdt(d,j) - mass(i)*h
          enddo
          dedt(i) = dedt(i) + mass(j)*he
          dedt(j) = dedt(j) + mass(i)*he
        endif
      enddo

c     Change of specific internal energy de/dt = T ds/dt - p/rho vc,c:

      do i = 1, ntotal
        dedt(i) = tdsdt(i) + 0.5e0*dedt(i)
      enddo
      end
