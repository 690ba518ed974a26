! The legacy searches of legacy_sph/src (direct_find, link_list) and link_list's grid, callable
! from C++ through ISO_C_BINDING. Compiled with the benchmark's param.inc (one library per
! dimension), like the legacy routines it calls.

! direct_find on particles 1..ntotal: x(dim, ntotal), one h per particle.
subroutine bench_direct_find(ntotal, hsml, x, niac, pair_i, pair_j, w, dwdx, countiac) &
    bind(c, name='bench_direct_find')
  use, intrinsic :: iso_c_binding, only: c_int, c_double
  implicit none
  include 'param.inc'
  integer(c_int), intent(in) :: ntotal
  real(c_double), intent(in) :: hsml(*), x(dim, *)
  integer(c_int), intent(out) :: niac, pair_i(*), pair_j(*), countiac(*)
  real(c_double), intent(out) :: w(*), dwdx(dim, *)

  call direct_find(1, ntotal, hsml, x, niac, pair_i, pair_j, w, dwdx, countiac)
end subroutine bench_direct_find

! link_list on particles 1..ntotal with one h for all; the grid spans the limits last given to
! bench_set_grid_limits.
subroutine bench_link_list(ntotal, hsml, x, niac, pair_i, pair_j, w, dwdx, countiac) &
    bind(c, name='bench_link_list')
  use, intrinsic :: iso_c_binding, only: c_int, c_double
  implicit none
  include 'param.inc'
  integer(c_int), intent(in) :: ntotal
  real(c_double), intent(in) :: hsml, x(dim, *)
  integer(c_int), intent(out) :: niac, pair_i(*), pair_j(*), countiac(*)
  real(c_double), intent(out) :: w(*), dwdx(dim, *)

  call link_list(1, ntotal, hsml, x, niac, pair_i, pair_j, w, dwdx, countiac)
end subroutine bench_link_list

! The limits of the link_list grid (the COMMON of geom.inc), dim values each.
subroutine bench_set_grid_limits(lower, upper) bind(c, name='bench_set_grid_limits')
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  include 'param.inc'
  include 'geom.inc'
  real(c_double), intent(in) :: lower(dim), upper(dim)

  geo_min = 0
  geo_max = 0
  geo_min(1:dim) = lower
  geo_max(1:dim) = upper
end subroutine bench_set_grid_limits

! The grid that link_list builds for these particles (init_grid) and the cell of each particle
! (grid_geom): ng(3) cells per direction and reach(3) cells searched on each side (1 beyond
! dim), cell(3, ntotal). The benchmark counts link_list's candidates from them.
subroutine bench_link_list_cells(ntotal, hsml, x, ng, reach, cell) &
    bind(c, name='bench_link_list_cells')
  use, intrinsic :: iso_c_binding, only: c_int, c_double
  implicit none
  include 'param.inc'
  integer(c_int), intent(in) :: ntotal
  real(c_double), intent(in) :: hsml, x(dim, *)
  integer(c_int), intent(out) :: ng(3), reach(3), cell(3, *)
  integer, save :: grid(maxngx, maxngy, maxngz)
  integer :: ngridx(dim), ghsmlx(dim), gcell(3), i
  double precision :: maxgridx(dim), mingridx(dim), dgeomx(dim)

  call init_grid(ntotal, hsml, grid, ngridx, ghsmlx, maxgridx, mingridx, dgeomx)
  ng = 1
  reach = 0
  ng(1:dim) = ngridx
  reach(1:dim) = ghsmlx
  do i = 1, ntotal
    call grid_geom(i, x(1, i), ngridx, maxgridx, mingridx, dgeomx, gcell)
    cell(:, i) = gcell
  end do
end subroutine bench_link_list_cells
