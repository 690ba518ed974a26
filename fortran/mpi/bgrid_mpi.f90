!> Module bgrid_mpi: the pair finder of bgrid over MPI ranks, for Fortran.
!>
!> Each rank holds some of the N particles of a simulation, each with its global id (1..N over
!> all ranks). The finder assigns space to ranks (partition), moves the particles and any field
!> there (migrate), copies to each rank the other ranks' particles within reach of its own
!> (halo, appended after the local particles), and finds the pair list of each rank's particles
!> (find): every pair of the one-process list that holds a local particle, in the order of global
!> ids, with the same bits of w and dwdx as module bgrid gives for the whole set. A per-particle
!> sum over that list that adds to local particles only therefore runs in the one-process order
!> and gives the same bits on any number of ranks. The library is the C API of bgrid_mpi.h; see
!> there for every rule (which calls are collective, the balance of the bisection, the reach of
!> the halo).
!>
!>     use mpi_f08
!>     use bgrid_mpi
!>     type(bgrid_mpi_finder) :: f
!>     call f%create(MPI_COMM_WORLD)                     ! or an integer handle of 'use mpi'
!>     call f%partition(dim, n, x, gid, n_new)
!>     call f%migrate(dim, x, maxn)                      ! in place: x, gid, h and every field
!>     call f%migrate(1, gid, maxn)
!>     n = n_new
!>     call f%halo(dim, n, maxn, x, gid, n, h, skf, nghost)
!>     call f%find(dim, n, nghost, x, gid, n + nghost, h, skf, max_interaction, niac, &
!>                 pair_i, pair_j, w, dwdx, countiac)
!>     call f%update_ghosts(1, rho)                      ! owners' values into the ghost slots
!>     call f%gather(n, gid, 1, rho, rho_all)            ! rank 0: rho_all(N) by global id
!>
!> Arrays are those of a Liu & Liu program: x(dim, maxn), fields (ncomp, maxn), explicit counts.
!> Every call but is_created, rank and last_error is collective: all ranks call it, with the
!> same dim, skf and ncomp. Errors are agreed on by all ranks before any returns, so that every
!> rank gets the same stat and message (which names the rank and the global id at fault).
!>
!> Every procedure that can fail takes optional `stat` and `errmsg`, as in module bgrid. With
!> `stat` present, a failure sets it to the status code (BGRID_* of module bgrid, or
!> BGRID_ERROR_MPI) and `errmsg`, when present, to the library's message; nothing stops. With
!> `stat` absent, a failure prints the message on the error unit and stops with `error stop`.
!>
!> A finder is created by `create` (collective), freed by `destroy` (collective) and cannot be
!> copied. It is not freed when it goes out of scope, since freeing is collective and a
!> finalizer may run after MPI_Finalize; call `destroy` before MPI_Finalize.
module bgrid_mpi
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_ptr, c_null_ptr, c_char, &
                                         c_associated, c_f_pointer
  use, intrinsic :: iso_fortran_env, only: error_unit
  use mpi_f08, only: MPI_Comm
  use bgrid, only: BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, BGRID_ERROR_NONFINITE_COORDINATE, &
                   BGRID_ERROR_INVALID_SMOOTHING_LENGTH, BGRID_ERROR_CAPACITY_EXCEEDED, &
                   BGRID_ERROR_OUT_OF_MEMORY, BGRID_ERROR_INTERNAL
  implicit none
  private

  public :: bgrid_mpi_finder, bgrid_mpi_status_name_of
  public :: BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, BGRID_ERROR_NONFINITE_COORDINATE, &
            BGRID_ERROR_INVALID_SMOOTHING_LENGTH, BGRID_ERROR_CAPACITY_EXCEEDED, &
            BGRID_ERROR_OUT_OF_MEMORY, BGRID_ERROR_INTERNAL, BGRID_ERROR_MPI

  !> An MPI call failed (its error string is in the message).
  integer(c_int), parameter :: BGRID_ERROR_MPI = 7

  !> A distributed pair finder: a handle to the library's finder (null until created).
  type :: bgrid_mpi_finder
    private
    type(c_ptr) :: handle = c_null_ptr
  contains
    !> create(comm): on a type(MPI_Comm) of mpi_f08 or an integer handle of 'use mpi' (a created
    !> finder is destroyed first).
    generic :: create => create_f08, create_int
    procedure, private :: create_f08 => finder_create_f08
    procedure, private :: create_int => finder_create_int
    !> Frees the library finder (collective).
    procedure :: destroy => finder_destroy
    !> .true. while the finder holds a library finder.
    procedure :: is_created => finder_is_created
    !> This rank and the number of ranks of the finder's communicator.
    procedure :: rank => finder_rank
    !> partition(dim, n, x, gid, n_new): new owners by recursive coordinate bisection.
    procedure :: partition => finder_partition
    !> migrate(ncomp, field, maxn): a field (double or integer, field(maxn) or
    !> field(ncomp, maxn)) moved in place along the plan of the last partition.
    generic :: migrate => migrate_double, migrate_int, migrate_double2, migrate_int2
    procedure, private :: migrate_double => finder_migrate_double
    procedure, private :: migrate_int => finder_migrate_int
    procedure, private :: migrate_double2 => finder_migrate_double2
    procedure, private :: migrate_int2 => finder_migrate_int2
    !> halo(dim, n, maxn, x, gid, nh, h, skf, nghost): the ghosts after the local particles.
    procedure :: halo => finder_halo
    !> find(...): the pair list of the local particles, over locals and ghosts.
    procedure :: find => finder_find
    !> update_ghosts(ncomp, field): the owners' values into the ghost slots (field(*) or
    !> field(ncomp, *), double or integer).
    generic :: update_ghosts => update_ghosts_double, update_ghosts_int, update_ghosts_double2, &
                                update_ghosts_int2
    procedure, private :: update_ghosts_double => finder_update_ghosts_double
    procedure, private :: update_ghosts_int => finder_update_ghosts_int
    procedure, private :: update_ghosts_double2 => finder_update_ghosts_double2
    procedure, private :: update_ghosts_int2 => finder_update_ghosts_int2
    !> gather(n, gid, ncomp, field, out): a field on rank 0 in global-id order (field and out
    !> both of rank 1 or both of rank 2, double or integer).
    generic :: gather => gather_double, gather_int, gather_double2, gather_int2
    procedure, private :: gather_double => finder_gather_double
    procedure, private :: gather_int => finder_gather_int
    procedure, private :: gather_double2 => finder_gather_double2
    procedure, private :: gather_int2 => finder_gather_int2
    !> The library's message for the last failed call ('' after a success).
    procedure :: last_error => finder_last_error
    procedure, private :: copy_forbidden
    generic :: assignment(=) => copy_forbidden
  end type bgrid_mpi_finder

  interface
    function c_create_f(fortran_comm, out) bind(c, name='bgrid_mpi_create_f') result(status)
      import :: c_int, c_ptr
      integer(c_int), value :: fortran_comm
      type(c_ptr), intent(out) :: out
      integer(c_int) :: status
    end function c_create_f
    subroutine c_destroy(finder) bind(c, name='bgrid_mpi_destroy')
      import :: c_ptr
      type(c_ptr), value :: finder
    end subroutine c_destroy
    function c_last_error(finder) bind(c, name='bgrid_mpi_last_error') result(message)
      import :: c_ptr
      type(c_ptr), value :: finder
      type(c_ptr) :: message
    end function c_last_error
    function c_status_name(status) bind(c, name='bgrid_mpi_status_name') result(name)
      import :: c_int, c_ptr
      integer(c_int), value :: status
      type(c_ptr) :: name
    end function c_status_name
    function c_rank(finder, rank, size) bind(c, name='bgrid_mpi_rank') result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), intent(out) :: rank, size
      integer(c_int) :: status
    end function c_rank
    function c_partition(finder, dim, n, x, gid, n_new) bind(c, name='bgrid_mpi_partition') &
        result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: dim, n
      real(c_double), intent(in) :: x(*)
      integer(c_int), intent(in) :: gid(*)
      integer(c_int), intent(out) :: n_new
      integer(c_int) :: status
    end function c_partition
    ! The module migrates in place: in and out are the same array, which the C function reads
    ! whole before it writes (bgrid_mpi.h allows it), so both are inout here.
    function c_migrate_double(finder, ncomp, in, max_out, out) &
        bind(c, name='bgrid_mpi_migrate_double') result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: ncomp, max_out
      real(c_double), intent(inout) :: in(*), out(*)
      integer(c_int) :: status
    end function c_migrate_double
    function c_migrate_int(finder, ncomp, in, max_out, out) &
        bind(c, name='bgrid_mpi_migrate_int') result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: ncomp, max_out
      integer(c_int), intent(inout) :: in(*), out(*)
      integer(c_int) :: status
    end function c_migrate_int
    function c_halo(finder, dim, n, maxn, x, gid, nh, h, skf, nghost) &
        bind(c, name='bgrid_mpi_halo') result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: dim, n, maxn, nh, skf
      real(c_double), intent(inout) :: x(*), h(*)
      integer(c_int), intent(inout) :: gid(*)
      integer(c_int), intent(out) :: nghost
      integer(c_int) :: status
    end function c_halo
    function c_find(finder, dim, n, nghost, x, gid, nh, h, skf, max_interaction, niac, pair_i, &
                    pair_j, w, dwdx, countiac) bind(c, name='bgrid_mpi_find') result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: dim, n, nghost, nh, skf, max_interaction
      real(c_double), intent(in) :: x(*), h(*)
      integer(c_int), intent(in) :: gid(*)
      integer(c_int), intent(out) :: niac
      integer(c_int), intent(out) :: pair_i(*), pair_j(*), countiac(*)
      real(c_double), intent(out) :: w(*), dwdx(*)
      integer(c_int) :: status
    end function c_find
    function c_update_ghosts_double(finder, ncomp, field) &
        bind(c, name='bgrid_mpi_update_ghosts_double') result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: ncomp
      real(c_double), intent(inout) :: field(*)
      integer(c_int) :: status
    end function c_update_ghosts_double
    function c_update_ghosts_int(finder, ncomp, field) &
        bind(c, name='bgrid_mpi_update_ghosts_int') result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: ncomp
      integer(c_int), intent(inout) :: field(*)
      integer(c_int) :: status
    end function c_update_ghosts_int
    function c_gather_double(finder, n, gid, ncomp, field, out) &
        bind(c, name='bgrid_mpi_gather_double') result(status)
      import :: c_int, c_double, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: n, ncomp
      integer(c_int), intent(in) :: gid(*)
      real(c_double), intent(in) :: field(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: status
    end function c_gather_double
    function c_gather_int(finder, n, gid, ncomp, field, out) &
        bind(c, name='bgrid_mpi_gather_int') result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: finder
      integer(c_int), value :: n, ncomp
      integer(c_int), intent(in) :: gid(*)
      integer(c_int), intent(in) :: field(*)
      integer(c_int), intent(out) :: out(*)
      integer(c_int) :: status
    end function c_gather_int
  end interface

contains

  !> A short name for a status code, e.g. 'capacity exceeded', 'MPI error'.
  function bgrid_mpi_status_name_of(status) result(name)
    integer, intent(in) :: status
    character(len=:), allocatable :: name
    name = c_string(c_status_name(int(status, c_int)))
  end function bgrid_mpi_status_name_of

  !> Creates the finder on comm (collective), a type(MPI_Comm) of mpi_f08.
  subroutine finder_create_f08(this, comm, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    type(MPI_Comm), intent(in) :: comm
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    ! MPI_VAL is the handle of 'use mpi', which the library converts with MPI_Comm_f2c.
    call finder_create_int(this, comm%MPI_VAL, stat, errmsg)
  end subroutine finder_create_f08

  !> Creates the finder on comm (collective), an integer handle of 'use mpi' or mpif.h.
  subroutine finder_create_int(this, comm, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: comm
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status

    call this%destroy()
    status = c_create_f(int(comm, c_int), this%handle)
    if (status /= BGRID_OK) this%handle = c_null_ptr
    ! A failed create leaves no finder to hold a message; the status names the cause.
    call report(status, 'bgrid_mpi_create: '//c_string(c_status_name(status)), stat, errmsg)
  end subroutine finder_create_int

  subroutine finder_destroy(this)
    class(bgrid_mpi_finder), intent(inout) :: this
    if (c_associated(this%handle)) call c_destroy(this%handle)
    this%handle = c_null_ptr
  end subroutine finder_destroy

  logical function finder_is_created(this)
    class(bgrid_mpi_finder), intent(in) :: this
    finder_is_created = c_associated(this%handle)
  end function finder_is_created

  !> This rank (0-based) and the number of ranks (not collective).
  subroutine finder_rank(this, rank, size, stat, errmsg)
    class(bgrid_mpi_finder), intent(in) :: this
    integer, intent(out) :: rank, size
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: r, s, status

    rank = 0
    size = 0
    if (.not. created(this, 'rank', stat, errmsg)) return
    status = c_rank(this%handle, r, s)
    if (status == BGRID_OK) then
      rank = r
      size = s
    end if
    call report(status, this%last_error(), stat, errmsg)
  end subroutine finder_rank

  !> Assigns space to ranks and keeps the plan that moves each particle (collective).
  !> x(dim, n) and gid(n) are this rank's particles (over all ranks each of 1..N once); n_new is
  !> the count this rank holds after migrate. On failure the previous plan is kept and n_new is
  !> not written.
  subroutine finder_partition(this, dim, n, x, gid, n_new, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: dim, n
    real(c_double), intent(in) :: x(dim, *)
    integer(c_int), intent(in) :: gid(*)
    integer, intent(inout) :: n_new
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status, nn

    if (.not. created(this, 'partition', stat, errmsg)) return
    status = c_partition(this%handle, int(dim, c_int), int(n, c_int), x, gid, nn)
    if (status == BGRID_OK) n_new = nn
    call report(status, this%last_error(), stat, errmsg)
  end subroutine finder_partition

  !> Moves field(ncomp, *) in place along the plan of the last partition (collective): on entry
  !> the particles in the order given to partition, on return the n_new of this rank in
  !> increasing global-id order. maxn is the capacity of field in particles (>= both counts).
  subroutine finder_migrate_double(this, ncomp, field, maxn, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp, maxn
    real(c_double), intent(inout) :: field(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'migrate', stat, errmsg)) return
    call report(c_migrate_double(this%handle, int(ncomp, c_int), field, int(maxn, c_int), &
                                 field), this%last_error(), stat, errmsg)
  end subroutine finder_migrate_double

  !> migrate for an integer field (global ids, particle types).
  subroutine finder_migrate_int(this, ncomp, field, maxn, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp, maxn
    integer(c_int), intent(inout) :: field(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'migrate', stat, errmsg)) return
    call report(c_migrate_int(this%handle, int(ncomp, c_int), field, int(maxn, c_int), field), &
                this%last_error(), stat, errmsg)
  end subroutine finder_migrate_int

  !> Appends to x, gid (and h when nh == n) the other ranks' particles within reach of this
  !> rank's n (collective), in slots n+1..n+nghost, and keeps the plan for update_ghosts.
  !> nh is 1 (one h, the same on every rank) or n. On BGRID_ERROR_CAPACITY_EXCEEDED (n + nghost
  !> > maxn on some rank) nghost is the required count and nothing is written.
  subroutine finder_halo(this, dim, n, maxn, x, gid, nh, h, skf, nghost, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: dim, n, maxn, nh, skf
    real(c_double), intent(inout) :: x(dim, *), h(*)
    integer(c_int), intent(inout) :: gid(*)
    integer, intent(out) :: nghost
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status, ng

    nghost = 0
    if (.not. created(this, 'halo', stat, errmsg)) return
    ng = 0
    status = c_halo(this%handle, int(dim, c_int), int(n, c_int), int(maxn, c_int), x, gid, &
                    int(nh, c_int), h, int(skf, c_int), ng)
    nghost = ng
    call report(status, this%last_error(), stat, errmsg)
  end subroutine finder_halo

  !> The pair list of this rank's n particles over the n + nghost of x and gid (collective only
  !> to agree on errors): every one-process pair with a local particle, lower global id first,
  !> sorted by global ids, with the one-process w and dwdx bit for bit; pair indices are local
  !> (ghosts are n+1..n+nghost). nh is 1 or n + nghost. countiac(n + nghost): for a local
  !> particle its one-process count, for a ghost its count in this list. On
  !> BGRID_ERROR_CAPACITY_EXCEEDED niac is this rank's required count.
  subroutine finder_find(this, dim, n, nghost, x, gid, nh, h, skf, max_interaction, niac, &
                         pair_i, pair_j, w, dwdx, countiac, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: dim, n, nghost, nh, skf, max_interaction
    real(c_double), intent(in) :: x(dim, *), h(*)
    integer(c_int), intent(in) :: gid(*)
    integer, intent(out) :: niac
    integer(c_int), intent(out) :: pair_i(*), pair_j(*), countiac(*)
    real(c_double), intent(out) :: w(*), dwdx(dim, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status, nc

    niac = 0
    if (.not. created(this, 'find', stat, errmsg)) return
    nc = 0
    status = c_find(this%handle, int(dim, c_int), int(n, c_int), int(nghost, c_int), x, gid, &
                    int(nh, c_int), h, int(skf, c_int), int(max_interaction, c_int), nc, &
                    pair_i, pair_j, w, dwdx, countiac)
    niac = nc
    call report(status, this%last_error(), stat, errmsg)
  end subroutine finder_find

  !> Writes the owners' values of field(ncomp, *) into the ghost slots (collective), along the
  !> plan of the last halo; the local values are only read.
  subroutine finder_update_ghosts_double(this, ncomp, field, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp
    real(c_double), intent(inout) :: field(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'update_ghosts', stat, errmsg)) return
    call report(c_update_ghosts_double(this%handle, int(ncomp, c_int), field), &
                this%last_error(), stat, errmsg)
  end subroutine finder_update_ghosts_double

  !> update_ghosts for an integer field.
  subroutine finder_update_ghosts_int(this, ncomp, field, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp
    integer(c_int), intent(inout) :: field(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'update_ghosts', stat, errmsg)) return
    call report(c_update_ghosts_int(this%handle, int(ncomp, c_int), field), this%last_error(), &
                stat, errmsg)
  end subroutine finder_update_ghosts_int

  !> Collects field(ncomp, n) of every rank on rank 0 (collective): out(:, g) is the value of
  !> global id g, out(ncomp, N) with N the sum of n. out is not written on the other ranks.
  subroutine finder_gather_double(this, n, gid, ncomp, field, out, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: n, ncomp
    integer(c_int), intent(in) :: gid(*)
    real(c_double), intent(in) :: field(*)
    real(c_double), intent(inout) :: out(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'gather', stat, errmsg)) return
    call report(c_gather_double(this%handle, int(n, c_int), gid, int(ncomp, c_int), field, out), &
                this%last_error(), stat, errmsg)
  end subroutine finder_gather_double

  !> gather for an integer field.
  subroutine finder_gather_int(this, n, gid, ncomp, field, out, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: n, ncomp
    integer(c_int), intent(in) :: gid(*)
    integer(c_int), intent(in) :: field(*)
    integer(c_int), intent(inout) :: out(*)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'gather', stat, errmsg)) return
    call report(c_gather_int(this%handle, int(n, c_int), gid, int(ncomp, c_int), field, out), &
                this%last_error(), stat, errmsg)
  end subroutine finder_gather_int

  ! The forms for fields of rank 2, field(ncomp, *): a generic resolves by rank, so each rank
  ! has its own specific procedure; the library sees the same contiguous values.
  subroutine finder_migrate_double2(this, ncomp, field, maxn, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp, maxn
    real(c_double), intent(inout) :: field(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'migrate', stat, errmsg)) return
    call report(c_migrate_double(this%handle, int(ncomp, c_int), field, int(maxn, c_int), &
                                 field), this%last_error(), stat, errmsg)
  end subroutine finder_migrate_double2

  subroutine finder_migrate_int2(this, ncomp, field, maxn, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp, maxn
    integer(c_int), intent(inout) :: field(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'migrate', stat, errmsg)) return
    call report(c_migrate_int(this%handle, int(ncomp, c_int), field, int(maxn, c_int), field), &
                this%last_error(), stat, errmsg)
  end subroutine finder_migrate_int2

  subroutine finder_update_ghosts_double2(this, ncomp, field, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp
    real(c_double), intent(inout) :: field(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'update_ghosts', stat, errmsg)) return
    call report(c_update_ghosts_double(this%handle, int(ncomp, c_int), field), &
                this%last_error(), stat, errmsg)
  end subroutine finder_update_ghosts_double2

  subroutine finder_update_ghosts_int2(this, ncomp, field, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: ncomp
    integer(c_int), intent(inout) :: field(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'update_ghosts', stat, errmsg)) return
    call report(c_update_ghosts_int(this%handle, int(ncomp, c_int), field), this%last_error(), &
                stat, errmsg)
  end subroutine finder_update_ghosts_int2

  subroutine finder_gather_double2(this, n, gid, ncomp, field, out, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: n, ncomp
    integer(c_int), intent(in) :: gid(*)
    real(c_double), intent(in) :: field(ncomp, *)
    real(c_double), intent(inout) :: out(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'gather', stat, errmsg)) return
    call report(c_gather_double(this%handle, int(n, c_int), gid, int(ncomp, c_int), field, out), &
                this%last_error(), stat, errmsg)
  end subroutine finder_gather_double2

  subroutine finder_gather_int2(this, n, gid, ncomp, field, out, stat, errmsg)
    class(bgrid_mpi_finder), intent(inout) :: this
    integer, intent(in) :: n, ncomp
    integer(c_int), intent(in) :: gid(*)
    integer(c_int), intent(in) :: field(ncomp, *)
    integer(c_int), intent(inout) :: out(ncomp, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. created(this, 'gather', stat, errmsg)) return
    call report(c_gather_int(this%handle, int(n, c_int), gid, int(ncomp, c_int), field, out), &
                this%last_error(), stat, errmsg)
  end subroutine finder_gather_int2

  function finder_last_error(this) result(message)
    class(bgrid_mpi_finder), intent(in) :: this
    character(len=:), allocatable :: message
    if (c_associated(this%handle)) then
      message = c_string(c_last_error(this%handle))
    else
      message = ''
    end if
  end function finder_last_error

  ! A copied handle would be destroyed twice, so only finders that hold no library finder may
  ! be assigned; a finder is passed by reference instead.
  subroutine copy_forbidden(this, other)
    class(bgrid_mpi_finder), intent(inout) :: this
    class(bgrid_mpi_finder), intent(in) :: other
    if (c_associated(this%handle) .or. c_associated(other%handle)) then
      write (error_unit, '(a)') 'bgrid_mpi: a created bgrid_mpi_finder cannot be copied or '// &
        'overwritten; pass it by reference'
      error stop 1
    end if
  end subroutine copy_forbidden

  ! .true. when the finder is created; otherwise the error is reported. Creation is collective
  ! and needs the communicator, so it is never implicit here (unlike module bgrid). Every rank
  ! of a correct program has created its finder or none has, so the error is the same on every
  ! rank and no rank waits for another.
  logical function created(this, what, stat, errmsg)
    class(bgrid_mpi_finder), intent(in) :: this
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    created = c_associated(this%handle)
    if (created) then
      if (present(stat)) stat = BGRID_OK
    else
      call report(BGRID_ERROR_INVALID_ARGUMENT, what//': the finder is not created '// &
                  '(call create(comm) first)', stat, errmsg)
    end if
  end function created

  ! The status into stat (and the message into errmsg on failure), or on a failure without
  ! stat the message on the error unit and error stop.
  subroutine report(status, message, stat, errmsg)
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: message
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (present(stat)) then
      stat = status
      if (status /= BGRID_OK .and. present(errmsg)) errmsg = message
    else if (status /= BGRID_OK) then
      write (error_unit, '(a)') 'bgrid_mpi: '//message
      error stop 1
    end if
  end subroutine report

  ! A copy of a NUL-terminated C string; '' for a null pointer.
  function c_string(ptr) result(str)
    type(c_ptr), intent(in) :: ptr
    character(len=:), allocatable :: str
    character(kind=c_char), pointer :: chars(:)
    integer :: n

    if (.not. c_associated(ptr)) then
      str = ''
      return
    end if
    call c_f_pointer(ptr, chars, [huge(0)])
    n = 0
    do while (chars(n + 1) /= achar(0))
      n = n + 1
    end do
    allocate (character(len=n) :: str)
    str = transfer(chars(1:n), str)
  end function c_string

end module bgrid_mpi
