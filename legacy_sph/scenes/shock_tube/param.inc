! param.inc of the 1-D shock tube: the book's switch values (Liu & Liu,
! chapter 4).  PARAMETER constants only, one PARAMETER statement per
! name written "parameter (name = value)", so that the build can set a
! value by name.  Comments start with '!' and no statement is
! continued, so fixed-form and free-form sources can both include it.
! Every routine of a program must be compiled with the same param.inc.
!
! dim : dimension of the problem (1, 2 or 3)
      integer dim
      parameter (dim = 1)
! maxn : maximum number of particles, real and virtual together
! (10000 particles, the largest case of the bounding-grid paper)
      integer maxn
      parameter (maxn = 12000)
! max_interaction : maximum number of interaction pairs
      integer max_interaction
      parameter (max_interaction = 100*maxn)
! Allowed coordinate range of the original link_list grid.  Kept for
! interface compatibility; our link_list takes its grid limits from the
! scene instead (see legacy_sph/README.md).
      double precision x_maxgeom
      parameter (x_maxgeom = 10.e0)
      double precision x_mingeom
      parameter (x_mingeom = -10.e0)
      double precision y_maxgeom
      parameter (y_maxgeom = 10.e0)
      double precision y_mingeom
      parameter (y_mingeom = -10.e0)
      double precision z_maxgeom
      parameter (z_maxgeom = 10.e0)
      double precision z_mingeom
      parameter (z_mingeom = -10.e0)
! Largest link_list grid, cells per direction.  The original declared
! these twice, inside link_list and init_grid; here they live once.
! 1-D: maxngx = maxn, maxngy = maxngz = 1.
      integer maxngx
      parameter (maxngx = maxn)
      integer maxngy
      parameter (maxngy = 1)
      integer maxngz
      parameter (maxngz = 1)
! pa_sph : particle approximation of the momentum and energy equations
!   1 : (p(i)+p(j))/(rho(i)*rho(j))
!   2 : p(i)/rho(i)**2 + p(j)/rho(j)**2
      integer pa_sph
      parameter (pa_sph = 2)
! nnps : nearest neighbour particle search
!   1 : direct_find (all pairs)
!   2 : link_list (sorting grid linked list)
!   3 : tree search (never shipped; stops with a message)
      integer nnps
      parameter (nnps = 1)
! sle : smoothing length evolution
!   0 : keep h;  1 : h = fac*(m/rho)**(1/dim);
!   2 : dh/dt = (-1/dim)*(h/rho)*(drho/dt);  3 : not implemented
      integer sle
      parameter (sle = 0)
! skf : smoothing kernel
!   1 : cubic spline (W4, Monaghan 1985), support 2h
!   2 : Gauss (Gingold and Monaghan 1981), support 3h
!   3 : quintic spline (Morris 1997), support 3h
      integer skf
      parameter (skf = 1)
! summation_density : .true. summation density, .false. continuity
      logical summation_density
      parameter (summation_density = .true.)
! average_velocity : XSPH velocity correction (Monaghan 1992)
      logical average_velocity
      parameter (average_velocity = .false.)
! config_input : .true. load the initial particles from f_*.dat
      logical config_input
      parameter (config_input = .false.)
! virtual_part : use virtual (boundary) particles
      logical virtual_part
      parameter (virtual_part = .false.)
! vp_input : .true. load the virtual particles from *_vp.dat
      logical vp_input
      parameter (vp_input = .false.)
! visc : physical viscosity
      logical visc
      parameter (visc = .false.)
! ex_force : external forces (gravity, boundary repulsion)
      logical ex_force
      parameter (ex_force = .false.)
! visc_artificial : Monaghan artificial viscosity
      logical visc_artificial
      parameter (visc_artificial = .true.)
! heat_artificial : artificial heat conduction
      logical heat_artificial
      parameter (heat_artificial = .false.)
! self_gravity : gravity in the last coordinate
      logical self_gravity
      parameter (self_gravity = .false.)
! nor_density : normalise the summation density (CSPM)
      logical nor_density
      parameter (nor_density = .false.)
! nsym : symmetry of the 1-D problem, 0 none, 1 axis, 2 centre
      integer nsym
      parameter (nsym = 0)
! int_stat : print the interaction statistics
      logical int_stat
      parameter (int_stat = .true.)
! print_step : steps between screen prints
! save_step : steps between saves of the particle state
! (run defaults; a run namelist may change them for the integrator,
! while the neighbour searches always use these values)
      integer print_step
      parameter (print_step = 100)
      integer save_step
      parameter (save_step = 500)
! moni_particle : particle whose accelerations are printed
      integer moni_particle
      parameter (moni_particle = 1600)
! pi : written without a D exponent, as in the original, so it holds
! the single precision value 3.1415927410125732
      double precision pi
      parameter (pi = 3.14159265358979323846)
! scene_case : the initial state the scene generator makes (our
! addition, for the hard cases; see legacy_sph/README.md)
!   0 : the book's (Sod shock tube, shear cavity)
!   1 : strong shock tube, pressure ratio 1e4 (tube only)
!   2 : Toro's "123" double rarefaction (tube only)
!   3 : the book's, with some particles doubled in place
!   4 : the book's, with some particles far outside the domain
      integer scene_case
      parameter (scene_case = 0)
! Wall treatment of the cavity (our additions, for the accuracy study's
! search for what keeps the cavity from converging; the defaults are
! the book's walls; see legacy_sph/README.md):
! wall_rows : rows of virtual particles per wall; 1 is the book's row
!   on the wall, each further row dx/2 further out at the book's
!   spacing dx/2, with the mass rho*(dx/2)**2 of its area
      integer wall_rows
      parameter (wall_rows = 1)
! wall_mirror : .true. gives each virtual particle beyond the wall the
!   tangential velocity of the fluid's profile extrapolated linearly
!   through the wall velocity (no-slip); .false. the wall's velocity
      logical wall_mirror
      parameter (wall_mirror = .false.)
! wall_d_scaled : .true. scales the wall force's strength D with the
!   spacing (D = 1e-2 at the book's 2.5e-5), as r0 is; .false. keeps D
      logical wall_d_scaled
      parameter (wall_d_scaled = .false.)
! probe_speed : a diagnostic, off at 0: every real particle faster than
!   probe_speed times the reference speed of the speed guard has the
!   parts of its velocity change written to probe.dat at every step
      double precision probe_speed
      parameter (probe_speed = 0.d0)
! Scene switches: exactly one of them is .true.
      logical shocktube
      parameter (shocktube = .true.)
      logical shearcavity
      parameter (shearcavity = .false.)
