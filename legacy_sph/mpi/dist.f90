! The distributed run's calls into MPI and bgrid_mpi, for the fixed-form routines of
! legacy_sph/mpi/, which call them as external subroutines and share the counts of dist.inc.
! The finder lives in module sph_dist_finder; every call here is collective unless it says
! otherwise, and a failure of bgrid_mpi stops every rank with its message (the library agrees on
! errors, so no rank waits for another).
!
! Free form, unlike the rest of legacy_sph: this file is where the Fortran 2008 bindings of MPI
! (mpi_f08, whose communicator is a derived type) and the finder of module bgrid_mpi (a type
! with type-bound procedures) are used, and it keeps them out of the fixed-form routines, which
! stay Fortran 77 apart from their calls to these subroutines.
module sph_dist_finder
  use bgrid_mpi, only: bgrid_mpi_finder
  implicit none
  private
  type(bgrid_mpi_finder), public, save :: finder
end module sph_dist_finder

! MPI, the finder and the partition interval, from the environment variable
! SPH_MPI_PARTITION_EVERY (steps between two partitions, default 10): the files do not depend on
! it, only the work does. A bad value, or a switch this driver cannot distribute, stops the run
! on every rank with one line.
subroutine dist_begin()
  use mpi_f08
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  character(len=32) :: value
  integer :: length, status, every

  call MPI_Init()
  call MPI_Comm_rank(MPI_COMM_WORLD, dist_rank)
  call MPI_Comm_size(MPI_COMM_WORLD, dist_size)
  call finder%create(MPI_COMM_WORLD)
  dist_every = 10
  call get_environment_variable('SPH_MPI_PARTITION_EVERY', value, length, status)
  if (status == 0 .and. length > 0) then
    read (value, *, iostat=status) every
    if (status /= 0 .or. every < 1) then
      call run_fail('SPH_MPI_PARTITION_EVERY = '//trim(value)//' is not a step count >= 1')
    end if
    dist_every = every
  end if
  if (heat_artificial) then
    ! art_heat sums a per-particle divergence over the pairs and then reads the neighbours'
    ! sums in a second pair loop, which would need a ghost update inside the book routine.
    call run_fail('heat_artificial is not supported by the MPI driver')
  end if
  if (wall_mirror) then
    ! wall_slip sets each virtual particle's velocity from its fluid neighbours' before the
    ! density: a rank would need them all, also those that are ghosts of other ranks.
    call run_fail('wall_mirror is not supported by the MPI driver')
  end if
  if (probe_speed > 0.d0) then
    ! The probe is a one-process diagnostic: it prints per-particle force breakdowns.
    call run_fail('probe_speed > 0 is not supported by the MPI driver')
  end if
  dist_nreal = 0
  dist_nvirt = 0
  dist_nl = 0
  dist_nlr = 0
  dist_ng = 0
  dist_vplaced = .false.
end subroutine dist_begin

subroutine dist_end()
  use mpi_f08
  use sph_dist_finder
  implicit none
  call finder%destroy()
  call MPI_Finalize()
end subroutine dist_end

! run_begin on one rank after the other: it makes the output folder and tries a file there,
! which two ranks must not do at the same time.
subroutine dist_run_begin(dt)
  use mpi_f08
  implicit none
  include 'param.inc'
  include 'dist.inc'
  double precision, intent(out) :: dt
  integer :: r

  do r = 0, dist_size - 1
    if (r == dist_rank) call run_begin(dt)
    call MPI_Barrier(MPI_COMM_WORLD)
  end do
end subroutine dist_run_begin

! Rank 0's integers to every rank (the step count read from standard input, the answer to "run
! more?", the particle count of input).
subroutine dist_bcast_int(n, values)
  use mpi_f08
  implicit none
  integer, intent(in) :: n
  integer, intent(inout) :: values(n)
  call MPI_Bcast(values, n, MPI_INTEGER, 0, MPI_COMM_WORLD)
end subroutine dist_bcast_int

! Rank 0's doubles to every rank.
subroutine dist_bcast_double(n, values)
  use mpi_f08
  implicit none
  integer, intent(in) :: n
  double precision, intent(inout) :: values(n)
  call MPI_Bcast(values, n, MPI_DOUBLE_PRECISION, 0, MPI_COMM_WORLD)
end subroutine dist_bcast_double

! New owners for the dist_nl particles of x (recursive coordinate bisection), then every field
! of the caller moves with dist_migrate_*; dist_partition_done then takes the new counts.
subroutine dist_partition(x, n_new)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  double precision, intent(in) :: x(dim, maxn)
  integer, intent(out) :: n_new
  call finder%partition(dim, dist_nl, x, dist_gid, n_new)
end subroutine dist_partition

subroutine dist_migrate_double(ncomp, field)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  integer, intent(in) :: ncomp
  double precision, intent(inout) :: field(ncomp, maxn)
  call finder%migrate(ncomp, field, maxn)
end subroutine dist_migrate_double

subroutine dist_migrate_int(ncomp, field)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  integer, intent(in) :: ncomp
  integer, intent(inout) :: field(ncomp, maxn)
  call finder%migrate(ncomp, field, maxn)
end subroutine dist_migrate_int

! After the migration of every field and of dist_gid: the new local counts (the real particles
! are the ids up to dist_nreal, which come first in increasing id) and no ghosts yet.
subroutine dist_partition_done(n_new)
  implicit none
  include 'param.inc'
  include 'dist.inc'
  integer, intent(in) :: n_new
  integer :: i

  dist_nl = n_new
  dist_nlr = 0
  do i = 1, dist_nl
    if (dist_gid(i) <= dist_nreal) dist_nlr = i
  end do
  dist_ng = 0
end subroutine dist_partition_done

! The ghosts of this rank's particles after them in x, hsml and dist_gid (one h per particle, as
! direct_find takes it); dist_ng their count.
subroutine dist_halo(x, hsml)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  double precision, intent(inout) :: x(dim, maxn), hsml(maxn)
  call finder%halo(dim, dist_nl, maxn, x, dist_gid, dist_nl, hsml, skf, dist_ng)
end subroutine dist_halo

! The pairs of this rank's particles over locals and ghosts, in the one-process order by global
! id, with direct_find's w and dwdx bit for bit; countiac as direct_find's for the locals.
subroutine dist_find(x, hsml, niac, pair_i, pair_j, w, dwdx, countiac)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  double precision, intent(in) :: x(dim, maxn), hsml(maxn)
  integer, intent(out) :: niac, pair_i(max_interaction), pair_j(max_interaction), countiac(maxn)
  double precision, intent(out) :: w(max_interaction), dwdx(dim, max_interaction)
  call finder%find(dim, dist_nl, dist_ng, x, dist_gid, dist_nl + dist_ng, hsml, skf, &
                   max_interaction, niac, pair_i, pair_j, w, dwdx, countiac)
end subroutine dist_find

! The owners' values of a field into its ghost slots.
subroutine dist_ghosts_double(ncomp, field)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  integer, intent(in) :: ncomp
  double precision, intent(inout) :: field(ncomp, maxn)
  call finder%update_ghosts(ncomp, field)
end subroutine dist_ghosts_double

subroutine dist_ghosts_int(ncomp, field)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  integer, intent(in) :: ncomp
  integer, intent(inout) :: field(ncomp, maxn)
  call finder%update_ghosts(ncomp, field)
end subroutine dist_ghosts_int

! The shear strain rate tensor of int_force for the ghosts: int_force sums it over the pairs and
! then reads it for both particles of a pair, so the ghosts need their owners' sums.
subroutine dist_tensor(txx, txy, txz, tyy, tyz, tzz)
  implicit none
  include 'param.inc'
  double precision, intent(inout) :: txx(maxn), txy(maxn), txz(maxn), tyy(maxn), tyz(maxn), &
                                     tzz(maxn)
  call dist_ghosts_double(1, txx)
  if (dim >= 2) then
    call dist_ghosts_double(1, txy)
    call dist_ghosts_double(1, tyy)
  end if
  if (dim == 3) then
    call dist_ghosts_double(1, txz)
    call dist_ghosts_double(1, tyz)
    call dist_ghosts_double(1, tzz)
  end if
end subroutine dist_tensor

! A field of this rank's dist_nl particles into all(ncomp, N) on rank 0, by global id (N the
! real and virtual particles); all is not written on the other ranks.
subroutine dist_gather_double(ncomp, field, all)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  integer, intent(in) :: ncomp
  double precision, intent(in) :: field(ncomp, maxn)
  double precision, intent(inout) :: all(ncomp, maxn)
  call finder%gather(dist_nl, dist_gid, ncomp, field, all)
end subroutine dist_gather_double

subroutine dist_gather_int(ncomp, field, all)
  use sph_dist_finder
  implicit none
  include 'param.inc'
  include 'dist.inc'
  integer, intent(in) :: ncomp
  integer, intent(in) :: field(ncomp, maxn)
  integer, intent(inout) :: all(ncomp, maxn)
  call finder%gather(dist_nl, dist_gid, ncomp, field, all)
end subroutine dist_gather_int
