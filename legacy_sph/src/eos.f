c-----------------------------------------------------------------------
      subroutine p_gas(rho, u, p, c)
c-----------------------------------------------------------------------
c     Gamma law equation of state of an ideal gas, gamma = 1.4.
c
c     rho  density                                                [in]
c     u    internal energy                                        [in]
c     p    pressure                                              [out]
c     c    sound velocity                                        [out]
c
c     c = sqrt((gamma-1)*u) as in the original, not the adiabatic
c     sqrt(gamma*(gamma-1)*u); it enters the artificial viscosity and
c     heat (kept for fidelity, see legacy_sph/README.md).
c-----------------------------------------------------------------------
      implicit none
      double precision rho, u, p, c
      double precision gamma

      gamma = 1.4
      p = (gamma-1) * rho * u
      c = sqrt((gamma-1) * u)
      end

c-----------------------------------------------------------------------
      subroutine p_art_water(rho, p, c)
c-----------------------------------------------------------------------
c     Artificial equation of state for the artificial compressibility
c     (Morris 1997): p = c**2*rho with c = 0.01, no reference density
c     subtracted.  (Monaghan's form p = b*((rho/rho0)**7 - 1) with
c     c = 1480 is the alternative the original leaves in comments.)
c
c     rho  density                                                [in]
c     p    pressure                                              [out]
c     c    sound velocity                                        [out]
c-----------------------------------------------------------------------
      implicit none
      double precision rho, p, c

      c = 0.01
      call water_sound(c)
      p = c**2 * rho
      end
