!> Module bgrid: the bgrid pair finder for modern Fortran.
!>
!> The finder returns the pair list of the Liu & Liu `direct_find` (one h per particle) or
!> `link_list` (one h for all) routines, bit for bit and in the same order: pairs i < j, sorted
!> by i then j, accepted when sqrt(sum_d (x(d,i) - x(d,j))**2) < scale_k * hbar, strictly, with
!> scale_k = 2 for skf = 1 and 3 for skf = 2, 3, and hbar = (h(i) + h(j))/2, or the one h.
!> Pair indices are 1-based; dwdx(:,k) is the kernel gradient with respect to particle i.
!>
!> The sorted order is the default (order = BGRID_ORDER_CANONICAL). With
!> order = BGRID_ORDER_ANY a find writes the same pairs, each with the same bits of w and dwdx,
!> and the same countiac, in an order of the library's choosing that may change with the thread
!> count; a program's sums over the pairs then round differently in the last bits.
!>
!>     use bgrid
!>     type(bgrid_finder) :: finder
!>     call finder%find(x, h, 1, niac, pair_i, pair_j, countiac, w=w, dwdx=dwdx, stat=stat)
!>
!> Every procedure that can fail takes optional `stat` and `errmsg`. With `stat` present, a
!> failure sets it to the status code (one of the BGRID_* constants; 0 is success) and `errmsg`,
!> when present, to the library's message; nothing stops. With `stat` absent, a failure prints
!> the message on the error unit and stops with `error stop`.
!>
!> A finder owns reusable buffers in the C++ library. It is created by its first use (or by
!> `create`), freed by `destroy` or when it goes out of scope, and cannot be copied.
module bgrid
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_ptr, c_null_ptr, c_char, &
                                         c_associated, c_f_pointer
  use, intrinsic :: iso_fortran_env, only: error_unit
  implicit none
  private

  ! The bind(C) interfaces and the status codes, shared with the F77 drop-in.
  include 'bgrid.fi'

  public :: bgrid_finder
  public :: bgrid_version, bgrid_version_number, bgrid_status_name_of
  public :: BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, BGRID_ERROR_NONFINITE_COORDINATE, &
            BGRID_ERROR_INVALID_SMOOTHING_LENGTH, BGRID_ERROR_CAPACITY_EXCEEDED, &
            BGRID_ERROR_OUT_OF_MEMORY, BGRID_ERROR_INTERNAL
  !> The pair orders of the optional argument order of find and find_legacy: sorted by pair_i,
  !> then pair_j (the default, direct_find's order), or any order of the library's choosing.
  public :: BGRID_ORDER_CANONICAL, BGRID_ORDER_ANY

  !> A bounding-grid pair finder: a handle to the library's finder (null until created).
  type :: bgrid_finder
    private
    type(c_ptr) :: handle = c_null_ptr
  contains
    !> Creates the library finder (a created one is destroyed and created anew).
    procedure :: create => finder_create
    !> Frees the library finder; a later use creates a new one.
    procedure :: destroy => finder_destroy
    !> .true. while the finder holds a library finder.
    procedure :: is_created => finder_is_created
    !> Divisions per axis for later finds in that dimension (all 0: automatic).
    procedure :: set_divisions => finder_set_divisions
    !> Number of OpenMP threads (0: the OpenMP default).
    procedure :: set_threads => finder_set_threads
    !> Find with assumed-shape arrays: dim, n and the capacities come from the shapes.
    procedure :: find => finder_find
    !> Find with the legacy arrays: x(dim,*), explicit counts and capacity.
    procedure :: find_legacy => finder_find_legacy
    !> The divisions per axis that the last find used.
    procedure :: divisions_used => finder_divisions_used
    !> The bytes held by the library's buffers.
    procedure :: memory_bytes => finder_memory_bytes
    !> The pair count of the last find, also when it exceeded the capacity.
    procedure :: required_pairs => finder_required_pairs
    !> The library's message for the last failed call ('' after a success).
    procedure :: last_error => finder_last_error
    procedure, private :: copy_forbidden
    generic :: assignment(=) => copy_forbidden
    final :: finder_final
  end type bgrid_finder

contains

  !> The linked library's version as "major.minor.patch".
  function bgrid_version() result(version)
    character(len=:), allocatable :: version
    version = c_string(bgrid_version_string())
  end function bgrid_version

  !> A short name for a status code, e.g. 'capacity exceeded'.
  function bgrid_status_name_of(status) result(name)
    integer, intent(in) :: status
    character(len=:), allocatable :: name
    name = c_string(bgrid_status_name(int(status, c_int)))
  end function bgrid_status_name_of

  subroutine finder_create(this, stat, errmsg)
    class(bgrid_finder), intent(inout) :: this
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status

    call this%destroy()
    status = bgrid_create(this%handle)
    if (status /= BGRID_OK) this%handle = c_null_ptr
    call report(status, 'bgrid_create: '//c_string(bgrid_status_name(status)), stat, errmsg)
  end subroutine finder_create

  subroutine finder_destroy(this)
    class(bgrid_finder), intent(inout) :: this
    if (c_associated(this%handle)) call bgrid_destroy(this%handle)
    this%handle = c_null_ptr
  end subroutine finder_destroy

  logical function finder_is_created(this)
    class(bgrid_finder), intent(in) :: this
    finder_is_created = c_associated(this%handle)
  end function finder_is_created

  subroutine finder_set_divisions(this, divisions, stat, errmsg)
    class(bgrid_finder), intent(inout) :: this
    !> One value per axis (its size is the dimension they apply to): all 0, or all >= 1.
    integer, intent(in) :: divisions(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: div(3)

    if (.not. ensure_created(this, stat, errmsg)) return
    if (size(divisions) < 1 .or. size(divisions) > 3) then
      call report(BGRID_ERROR_INVALID_ARGUMENT, 'set_divisions: give 1 to 3 values, one per axis', &
                  stat, errmsg)
      return
    end if
    div = 0
    div(1:size(divisions)) = int(divisions, c_int)
    call report(bgrid_set_divisions(this%handle, int(size(divisions), c_int), div), &
                this%last_error(), stat, errmsg)
  end subroutine finder_set_divisions

  subroutine finder_set_threads(this, threads, stat, errmsg)
    class(bgrid_finder), intent(inout) :: this
    integer, intent(in) :: threads
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (.not. ensure_created(this, stat, errmsg)) return
    call report(bgrid_set_threads(this%handle, int(threads, c_int)), this%last_error(), &
                stat, errmsg)
  end subroutine finder_set_threads

  !> Finds all pairs of the particles x(:, 1:n).
  !>
  !> dim = size(x, 1) and n = size(x, 2). h has one element (the same h for all particles, the
  !> link_list form) or n (one per particle, the direct_find form). The capacity is the smallest
  !> of size(pair_i), size(pair_j) and, when given, size(w) and size(dwdx, 2). Without w and
  !> dwdx only the pairs and counts are written (pairs-only mode).
  !> On BGRID_ERROR_CAPACITY_EXCEEDED, niac is the number of pairs needed; retry with arrays
  !> that large. order (pass it by keyword) is BGRID_ORDER_CANONICAL (the default) or
  !> BGRID_ORDER_ANY; another value is a BGRID_ERROR_INVALID_ARGUMENT.
  subroutine finder_find(this, x, h, skf, niac, pair_i, pair_j, countiac, w, dwdx, stat, errmsg, &
                         order)
    class(bgrid_finder), intent(inout) :: this
    real(c_double), intent(in), contiguous :: x(:, :)
    real(c_double), intent(in), contiguous :: h(:)
    integer, intent(in) :: skf
    integer(c_int), intent(out) :: niac
    integer(c_int), intent(out), contiguous :: pair_i(:), pair_j(:)
    integer(c_int), intent(out), contiguous :: countiac(:)
    real(c_double), intent(out), contiguous, optional :: w(:)
    real(c_double), intent(out), contiguous, optional :: dwdx(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer, intent(in), optional :: order
    integer :: ndim, n, nh, capacity
    real(c_double) :: no_w(1), no_dwdx(1)

    niac = 0
    if (.not. valid_order(order, stat, errmsg)) return
    ndim = size(x, 1)
    n = size(x, 2)
    capacity = min(size(pair_i), size(pair_j))
    if (present(w) .neqv. present(dwdx)) then
      call report(BGRID_ERROR_INVALID_ARGUMENT, 'find: give both w and dwdx, or neither', &
                  stat, errmsg)
      return
    end if
    if (present(w)) then
      capacity = min(capacity, size(w), size(dwdx, 2))
      if (size(dwdx, 1) /= ndim .and. capacity > 0) then
        call report(BGRID_ERROR_INVALID_ARGUMENT, 'find: size(dwdx, 1) must equal size(x, 1)', &
                    stat, errmsg)
        return
      end if
    end if
    if (size(h) == 1) then
      nh = 1
    else if (size(h) == n) then
      nh = n
    else
      call report(BGRID_ERROR_INVALID_ARGUMENT, &
                  'find: h must have 1 element or one per particle (size(x, 2))', stat, errmsg)
      return
    end if
    if (size(countiac) < n) then
      call report(BGRID_ERROR_INVALID_ARGUMENT, 'find: countiac must have size(x, 2) elements', &
                  stat, errmsg)
      return
    end if
    if (.not. ensure_created(this, stat, errmsg)) return

    if (present(w)) then
      call run_find(this, ndim, n, x, nh, h, skf, capacity, niac, pair_i, pair_j, w, dwdx, &
                    countiac, .false., order_of(order), stat, errmsg)
    else
      call run_find(this, ndim, n, x, nh, h, skf, capacity, niac, pair_i, pair_j, no_w, &
                    no_dwdx, countiac, .true., order_of(order), stat, errmsg)
    end if
  end subroutine finder_find

  !> Finds all pairs with the legacy argument layout: x(dim, *) with ntotal particles, nh = 1
  !> (hsml(1) for all) or nh = ntotal (one h each), arrays of max_interaction pairs. order as
  !> for find.
  subroutine finder_find_legacy(this, dim, ntotal, x, nh, hsml, skf, max_interaction, niac, &
                                pair_i, pair_j, w, dwdx, countiac, stat, errmsg, order)
    class(bgrid_finder), intent(inout) :: this
    integer, intent(in) :: dim, ntotal, nh, skf, max_interaction
    real(c_double), intent(in) :: x(dim, *), hsml(*)
    integer(c_int), intent(out) :: niac
    integer(c_int), intent(out) :: pair_i(*), pair_j(*), countiac(*)
    real(c_double), intent(out) :: w(*), dwdx(dim, *)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer, intent(in), optional :: order

    niac = 0
    if (.not. valid_order(order, stat, errmsg)) return
    if (.not. ensure_created(this, stat, errmsg)) return
    call run_find(this, dim, ntotal, x, nh, hsml, skf, max_interaction, niac, pair_i, pair_j, &
                  w, dwdx, countiac, .false., order_of(order), stat, errmsg)
  end subroutine finder_find_legacy

  function finder_divisions_used(this) result(divisions)
    class(bgrid_finder), intent(in) :: this
    integer :: divisions(3)
    integer(c_int) :: div(3)
    div = 0
    if (c_associated(this%handle)) then
      if (bgrid_divisions_used(this%handle, div) /= BGRID_OK) div = 0
    end if
    divisions = div
  end function finder_divisions_used

  function finder_memory_bytes(this) result(bytes)
    class(bgrid_finder), intent(in) :: this
    real(c_double) :: bytes
    bytes = bgrid_memory_bytes(this%handle)
  end function finder_memory_bytes

  function finder_required_pairs(this) result(pairs)
    class(bgrid_finder), intent(in) :: this
    real(c_double) :: pairs
    pairs = bgrid_required_pairs(this%handle)
  end function finder_required_pairs

  function finder_last_error(this) result(message)
    class(bgrid_finder), intent(in) :: this
    character(len=:), allocatable :: message
    if (c_associated(this%handle)) then
      message = c_string(bgrid_last_error(this%handle))
    else
      message = ''
    end if
  end function finder_last_error

  ! A copied handle would be freed twice, so only finders that hold no library finder may be
  ! assigned; a finder is passed by reference instead.
  subroutine copy_forbidden(this, other)
    class(bgrid_finder), intent(inout) :: this
    class(bgrid_finder), intent(in) :: other
    if (c_associated(this%handle) .or. c_associated(other%handle)) then
      write (error_unit, '(a)') 'bgrid: a created bgrid_finder cannot be copied or overwritten; '// &
        'pass it by reference'
      error stop 1
    end if
  end subroutine copy_forbidden

  subroutine finder_final(this)
    type(bgrid_finder), intent(inout) :: this
    if (c_associated(this%handle)) call bgrid_destroy(this%handle)
    this%handle = c_null_ptr
  end subroutine finder_final

  ! The one call into bgrid_find, shared by both find forms. The mode and the order are set on
  ! every call, because they are arguments of each find here, not settings of the finder.
  subroutine run_find(this, ndim, n, x, nh, h, skf, capacity, niac, pair_i, pair_j, w, dwdx, &
                      countiac, pairs_only, order, stat, errmsg)
    class(bgrid_finder), intent(inout) :: this
    integer, intent(in) :: ndim, n, nh, skf, capacity
    real(c_double), intent(in) :: x(*), h(*)
    integer(c_int), intent(out) :: niac, pair_i(*), pair_j(*), countiac(*)
    real(c_double), intent(out) :: w(*), dwdx(*)
    logical, intent(in) :: pairs_only
    integer, intent(in) :: order
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int) :: status

    status = bgrid_set_pairs_only(this%handle, merge(1_c_int, 0_c_int, pairs_only))
    if (status == BGRID_OK) status = bgrid_set_order(this%handle, int(order, c_int))
    if (status == BGRID_OK) then
      status = bgrid_find(this%handle, int(ndim, c_int), int(n, c_int), x, int(nh, c_int), h, &
                          int(skf, c_int), int(capacity, c_int), niac, pair_i, pair_j, w, dwdx, &
                          countiac)
    end if
    call report(status, this%last_error(), stat, errmsg)
  end subroutine run_find

  ! .true. when the optional order is absent or one of the two orders; otherwise the error is
  ! reported (checked before anything is written, like the other arguments).
  logical function valid_order(order, stat, errmsg)
    integer, intent(in), optional :: order
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    character(len=32) :: value

    valid_order = .true.
    if (present(stat)) stat = BGRID_OK
    if (.not. present(order)) return
    if (order == BGRID_ORDER_CANONICAL .or. order == BGRID_ORDER_ANY) return
    write (value, '(i0)') order
    call report(BGRID_ERROR_INVALID_ARGUMENT, 'find: order = '//trim(value)// &
                ' is neither BGRID_ORDER_CANONICAL (0) nor BGRID_ORDER_ANY (1)', stat, errmsg)
    valid_order = .false.
  end function valid_order

  ! The order of a find: the one given, or the canonical order.
  integer function order_of(order)
    integer, intent(in), optional :: order
    order_of = BGRID_ORDER_CANONICAL
    if (present(order)) order_of = order
  end function order_of

  ! Creates the library finder on first use; .false. (with the error reported) if that fails.
  logical function ensure_created(this, stat, errmsg)
    class(bgrid_finder), intent(inout) :: this
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer :: status

    if (.not. c_associated(this%handle)) then
      call this%create(status, errmsg)
      if (status /= BGRID_OK) then
        call report(status, 'bgrid_create: '//c_string(bgrid_status_name(int(status, c_int))), &
                    stat, errmsg)
        ensure_created = .false.
        return
      end if
    end if
    if (present(stat)) stat = BGRID_OK
    ensure_created = .true.
  end function ensure_created

  ! Hands a status to the caller: through stat/errmsg when stat is present, else as an
  ! error stop with the message when the status is a failure.
  subroutine report(status, message, stat, errmsg)
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: message
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg

    if (present(stat)) then
      stat = status
      if (status /= BGRID_OK .and. present(errmsg)) errmsg = message
    else if (status /= BGRID_OK) then
      write (error_unit, '(a)') 'bgrid: '//message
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

end module bgrid
