c-----------------------------------------------------------------------
      subroutine av_vel(ntotal, mass, niac, pair_i, pair_j, w, vx, rho,
     &           av)
c-----------------------------------------------------------------------
c     Average velocity correction of XSPH (Monaghan 1992):
c     av_i = epsilon * sum_j 2 m_j (v_j - v_i)/(rho_i + rho_j) W_ij.
c     The integrator adds av to the velocity itself (as the original).
c
c     ntotal  number of real particles                            [in]
c     mass    particle masses                                     [in]
c     niac    number of interaction pairs                         [in]
c     pair_i  list of first partner of interaction pair           [in]
c     pair_j  list of second partner of interaction pair          [in]
c     w       kernel for all interaction pairs                    [in]
c     vx      velocity of each particle                           [in]
c     rho     density of each particle                            [in]
c     av      average velocity correction of each particle       [out]
c
c     Pairs with virtual particles (j > ntotal) add to av(:,j) too,
c     entries that are never reset nor used (as in the original).
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer ntotal, niac, pair_i(max_interaction),
     &     pair_j(max_interaction)
      double precision mass(maxn), w(max_interaction), vx(dim,maxn),
     &     rho(maxn), av(dim,maxn)
      integer i, j, k, d
      double precision vcc, dvx(dim), epsilon

c     epsilon --- a small constant chosen by the user
c     (for the 1 dimensional shock tube problem, epsilon <= 0.3)

      epsilon = 0.3

      do i = 1, ntotal
        do d = 1, dim
          av(d,i) = 0.
        enddo
      enddo

      do k = 1, niac
        i = pair_i(k)
        j = pair_j(k)
        do d = 1, dim
          dvx(d) = vx(d,i) - vx(d,j)
          vcc = 2.*mass(j)*dvx(d)/(rho(i)+rho(j))*w(k)
          av(d, i) = av(d, i) - vcc
          vcc = 2.*mass(i)*dvx(d)/(rho(i)+rho(j))*w(k)
          av(d, j) = av(d, j) + vcc
        enddo
      enddo

      do i = 1, ntotal
        do d = 1, dim
          av(d,i) = epsilon * av(d,i)
        enddo
      enddo
      end
