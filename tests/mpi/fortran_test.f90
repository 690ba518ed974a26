! Module bgrid_mpi on 1-4 ranks against the serial module bgrid on the whole set.
!
!   mpiexec -n P bgrid_mpi_fortran_test pairs    pairs, bits, counts, migration, ghosts, gather
!   mpiexec -n P bgrid_mpi_fortran_test errors   bad input: the same stat and errmsg everywhere
!
! Every rank can compute the whole particle set (a deterministic function of the global id), so
! each checks its own part against the one-process pair list of module bgrid: the pairs with a
! local particle, in the same order (by global id), with the same bits of w and dwdx, and the
! one-process counts of its particles. A failed check prints one line naming the rank; the
! program ends with a non-zero status when any rank failed.
program bgrid_mpi_fortran_test
  use, intrinsic :: iso_fortran_env, only: int64, error_unit
  use mpi_f08
  use bgrid, only: bgrid_finder
  use bgrid_mpi
  implicit none

  integer :: rank, nranks, failures, total, nargs
  character(len=16) :: mode

  call MPI_Init()
  call MPI_Comm_rank(MPI_COMM_WORLD, rank)
  call MPI_Comm_size(MPI_COMM_WORLD, nranks)
  failures = 0
  nargs = command_argument_count()
  mode = ''
  if (nargs >= 1) call get_command_argument(1, mode)

  select case (trim(mode))
  case ('pairs')
    ! One run per dimension, kernel and communicator form (type(MPI_Comm) and integer).
    call check_pairs(1, 400, 1, .true.)
    call check_pairs(2, 900, 1, .false.)
    call check_pairs(3, 700, 2, .true.)
    call check_pairs(2, 600, 3, .true.)
  case ('errors')
    call check_errors()
  case default
    if (rank == 0) write (error_unit, '(a)') 'usage: bgrid_mpi_fortran_test pairs|errors'
    failures = 1
  end select

  call MPI_Allreduce(failures, total, 1, MPI_INTEGER, MPI_SUM, MPI_COMM_WORLD)
  if (rank == 0) then
    if (total == 0) then
      write (*, '(a,a,a,i0,a)') 'bgrid_mpi_fortran_test ', trim(mode), ': all checks passed on ', &
        nranks, ' ranks'
    else
      write (*, '(a,i0,a)') 'bgrid_mpi_fortran_test: ', total, ' failed checks'
    end if
  end if
  call MPI_Finalize()
  if (total /= 0) error stop 1

contains

  subroutine fail(what)
    character(len=*), intent(in) :: what
    write (error_unit, '(a,i0,a,a)') 'rank ', rank, ': FAILED: ', what
    failures = failures + 1
  end subroutine fail

  ! A uniform number in [0, 1) from a global id and a stream, the same on every rank.
  double precision function unit_random(g, stream)
    integer, intent(in) :: g, stream
    integer(int64) :: s
    integer :: k
    ! Park and Miller's minimal standard generator: every product fits in 64 bits.
    s = modulo(int(g, int64)*7919_int64 + int(stream, int64)*104729_int64 + 12345_int64, &
               2147483647_int64)
    do k = 1, 4
      s = modulo(s*48271_int64, 2147483647_int64)
    end do
    unit_random = dble(s)/2147483647.d0
  end function unit_random

  ! The whole set: n particles in a box of side about n**(1/dim) * spacing, with per-particle h
  ! within 20 % of 1.3 spacings, and a clustered corner so that the ranks' shares differ in
  ! shape.
  subroutine make_set(dim, n, x, h)
    integer, intent(in) :: dim, n
    double precision, intent(out) :: x(dim, n), h(n)
    integer :: g, d
    double precision :: side
    side = dble(n)**(1.d0/dim)
    do g = 1, n
      do d = 1, dim
        x(d, g) = side*unit_random(g, d)
        if (mod(g, 5) == 0) x(d, g) = 0.2d0*x(d, g)
      end do
      h(g) = 1.3d0*(0.8d0 + 0.4d0*unit_random(g, 7))
    end do
  end subroutine make_set

  logical function same_bits(a, b)
    double precision, intent(in) :: a, b
    same_bits = transfer(a, 0_int64) == transfer(b, 0_int64)
  end function same_bits

  subroutine check_pairs(dim, n, skf, f08)
    integer, intent(in) :: dim, n, skf
    logical, intent(in) :: f08
    integer, parameter :: maxp = 200000
    type(bgrid_mpi_finder) :: f
    type(bgrid_finder) :: serial
    double precision, allocatable :: xall(:, :), hall(:), x(:, :), h(:), fld(:, :), w(:), &
      dwdx(:, :), ws(:), dwdxs(:, :), ghostf(:), outf(:)
    integer, allocatable :: gid(:), pi(:), pj(:), cnt(:), pis(:), pjs(:), cnts(:), loc(:), &
      ghosti(:), outi(:)
    integer :: maxn, nl, nnew, ng, need, niac, niacs, g, i, k, m, stat, before
    character(len=200) :: msg
    character(len=80) :: tag

    write (tag, '(a,i0,a,i0,a,i0)') 'dim ', dim, ' n ', n, ' skf ', skf
    before = failures
    maxn = n
    allocate (xall(dim, n), hall(n), x(dim, maxn), h(maxn), fld(2, maxn), gid(maxn))
    call make_set(dim, n, xall, hall)

    ! The initial owners scramble the set: particle g on rank mod(7g, P), in decreasing id.
    nl = 0
    do g = n, 1, -1
      if (mod(7*g, nranks) == rank) then
        nl = nl + 1
        gid(nl) = g
        x(:, nl) = xall(:, g)
        h(nl) = hall(g)
        fld(1, nl) = dble(g)
        fld(2, nl) = -0.5d0*g
      end if
    end do

    msg = ''
    if (f08) then
      call f%create(MPI_COMM_WORLD, stat, msg)
    else
      call f%create(MPI_COMM_WORLD%MPI_VAL, stat, msg)
    end if
    if (stat /= BGRID_OK) call fail(trim(tag)//': create: '//trim(msg))
    call f%partition(dim, nl, x, gid, nnew, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': partition: '//trim(msg))
    call f%migrate(dim, x, maxn, stat, msg)
    if (stat == BGRID_OK) call f%migrate(1, h, maxn, stat, msg)
    if (stat == BGRID_OK) call f%migrate(2, fld, maxn, stat, msg)
    if (stat == BGRID_OK) call f%migrate(1, gid, maxn, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': migrate: '//trim(msg))
    nl = nnew

    ! Migrated: increasing ids, every field with its particle.
    do i = 1, nl
      g = gid(i)
      if (i > 1) then
        if (gid(i - 1) >= g) call fail(trim(tag)//': migrated ids not increasing')
      end if
      if (any(x(:, i) /= xall(:, g)) .or. h(i) /= hall(g) .or. fld(1, i) /= dble(g) .or. &
          fld(2, i) /= -0.5d0*g) call fail(trim(tag)//': a field did not move with its particle')
    end do

    ! A halo with no room for ghosts says how many it needs (ghosts are other ranks'
    ! particles, so the whole set's n always holds locals and ghosts).
    call f%halo(dim, nl, nl, x, gid, nl, h, skf, need, stat, msg)
    if (stat == BGRID_ERROR_CAPACITY_EXCEEDED) then
      if (nranks == 1) call fail(trim(tag)//': halo: ghosts on one rank')
    else if (stat /= BGRID_OK) then
      call fail(trim(tag)//': halo: '//trim(msg))
    end if
    call f%halo(dim, nl, maxn, x, gid, nl, h, skf, ng, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': halo: '//trim(msg))
    if (ng /= need) call fail(trim(tag)//': the halo''s required count is not its ghost count')
    do i = nl + 1, nl + ng
      g = gid(i)
      if (any(x(:, i) /= xall(:, g)) .or. h(i) /= hall(g)) &
        call fail(trim(tag)//': a ghost is not the owner''s particle')
    end do

    allocate (pi(maxp), pj(maxp), w(maxp), dwdx(dim, maxp), cnt(nl + ng))
    call f%find(dim, nl, ng, x, gid, nl + ng, h, skf, maxp, niac, pi, pj, w, dwdx, cnt, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': find: '//trim(msg))

    ! The one-process list of module bgrid on the whole set.
    allocate (pis(maxp), pjs(maxp), ws(maxp), dwdxs(dim, maxp), cnts(n))
    call serial%find_legacy(dim, n, xall, n, hall, skf, maxp, niacs, pis, pjs, ws, dwdxs, cnts, &
                            stat, msg)
    if (stat /= 0) call fail(trim(tag)//': serial find: '//trim(msg))

    ! loc(g): the local index of global id g, 0 when it is not local (ghosts excluded).
    allocate (loc(n))
    loc = 0
    do i = 1, nl
      loc(gid(i)) = i
    end do
    m = 0
    do k = 1, niacs
      if (loc(pis(k)) == 0 .and. loc(pjs(k)) == 0) cycle
      m = m + 1
      if (m > niac) exit
      if (gid(pi(m)) /= pis(k) .or. gid(pj(m)) /= pjs(k)) then
        call fail(trim(tag)//': a pair differs from the one-process list or its order')
        exit
      end if
      if (.not. same_bits(w(m), ws(k))) then
        call fail(trim(tag)//': w differs in its bits')
        exit
      end if
      if (any(transfer(dwdx(:, m), 0_int64, dim) /= transfer(dwdxs(:, k), 0_int64, dim))) then
        call fail(trim(tag)//': dwdx differs in its bits')
        exit
      end if
    end do
    if (m /= niac) call fail(trim(tag)//': the rank''s pair count differs from the one-process '// &
                             'pairs with a local particle')
    do i = 1, nl
      if (cnt(i) /= cnts(gid(i))) then
        call fail(trim(tag)//': countiac of a local particle differs')
        exit
      end if
    end do

    ! Ghost updates: the owners' values arrive, double and integer.
    allocate (ghostf(nl + ng), ghosti(nl + ng))
    do i = 1, nl
      ghostf(i) = 3.d0*gid(i) + 0.25d0
      ghosti(i) = -gid(i)
    end do
    ghostf(nl + 1:) = -1.d0
    ghosti(nl + 1:) = 0
    call f%update_ghosts(1, ghostf, stat, msg)
    if (stat == BGRID_OK) call f%update_ghosts(1, ghosti, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': update_ghosts: '//trim(msg))
    do i = nl + 1, nl + ng
      if (ghostf(i) /= 3.d0*gid(i) + 0.25d0 .or. ghosti(i) /= -gid(i)) &
        call fail(trim(tag)//': a ghost did not get its owner''s value')
    end do

    ! Gather: rank 0 holds every value by global id.
    allocate (outf(n), outi(n))
    outf = 0
    outi = 0
    call f%gather(nl, gid, 1, ghostf, outf, stat, msg)
    if (stat == BGRID_OK) call f%gather(nl, gid, 1, ghosti, outi, stat, msg)
    if (stat /= BGRID_OK) call fail(trim(tag)//': gather: '//trim(msg))
    if (rank == 0) then
      do g = 1, n
        if (outf(g) /= 3.d0*g + 0.25d0 .or. outi(g) /= -g) then
          call fail(trim(tag)//': gather put a value at the wrong id')
          exit
        end if
      end do
    end if

    call f%destroy()
    write (*, '(a,a,a,i0,a,i0,a,i0,a,i0,a,i0,a,a)') 'fortran pairs ', trim(tag), ': rank ', rank, &
      ' holds ', nl, ' particles and ', ng, ' ghosts, ', niac, ' of the ', niacs, &
      ' one-process pairs', merge(' (ok)    ', ' (FAILED)', failures == before)
  end subroutine check_pairs

  ! .true. when every rank has the same stat and the same message.
  logical function agreed(stat, msg)
    integer, intent(in) :: stat
    character(len=*), intent(in) :: msg
    integer :: lo(2), hi(2), mine(2), k
    mine(1) = stat
    mine(2) = len_trim(msg)
    do k = 1, len_trim(msg)
      mine(2) = mod(mine(2)*31 + ichar(msg(k:k)), 1000003)
    end do
    call MPI_Allreduce(mine, lo, 2, MPI_INTEGER, MPI_MIN, MPI_COMM_WORLD)
    call MPI_Allreduce(mine, hi, 2, MPI_INTEGER, MPI_MAX, MPI_COMM_WORLD)
    agreed = all(lo == hi)
  end function agreed

  subroutine expect(what, stat, want, msg, words)
    character(len=*), intent(in) :: what, msg, words
    integer, intent(in) :: stat, want
    if (stat /= want) then
      call fail(what//': stat '//bgrid_mpi_status_name_of(stat)//', expected '// &
                bgrid_mpi_status_name_of(want)//' ('//trim(msg)//')')
    else if (index(msg, words) == 0) then
      call fail(what//': the message "'//trim(msg)//'" does not say "'//words//'"')
    end if
    if (.not. agreed(stat, msg)) call fail(what//': stat or message differ between ranks')
  end subroutine expect

  subroutine check_errors()
    integer, parameter :: n = 40, maxn = 200, dim = 2
    type(bgrid_mpi_finder) :: f, never
    double precision :: x(dim, maxn), h(maxn), fld(2, maxn), w(maxn), dwdx(dim, maxn)
    integer :: gid(maxn), pi(maxn), pj(maxn), cnt(maxn)
    integer :: nl, nnew, ng, niac, stat, g, ncomp
    character(len=300) :: msg
    double precision :: xall(dim, n), hall(n), zero

    call make_set(dim, n, xall, hall)
    nl = 0
    do g = 1, n
      if (mod(g, nranks) == rank) then
        nl = nl + 1
        gid(nl) = g
        x(:, nl) = xall(:, g)
        h(nl) = hall(g)
      end if
    end do

    ! A finder that was never created: a clear error, no call into the library.
    msg = ''
    call never%halo(dim, nl, maxn, x, gid, nl, h, 1, ng, stat, msg)
    call expect('halo before create', stat, BGRID_ERROR_INVALID_ARGUMENT, msg, 'not created')

    call f%create(MPI_COMM_WORLD, stat, msg)
    if (stat /= BGRID_OK) call fail('create: '//trim(msg))

    ! A repeated global id, on the last rank: every rank gets the error, with the same text.
    msg = ''
    nnew = -7
    g = gid(1)
    if (rank == nranks - 1) gid(1) = gid(2)
    call f%partition(dim, nl, x, gid, nnew, stat, msg)
    call expect('repeated global id', stat, BGRID_ERROR_INVALID_ARGUMENT, msg, 'global id')
    if (nnew /= -7) call fail('repeated global id: n_new was written')
    gid(1) = g

    ! A NaN coordinate on the last rank.
    zero = 0.d0
    if (rank == nranks - 1) x(2, nl) = zero/zero
    call f%partition(dim, nl, x, gid, nnew, stat, msg)
    call expect('NaN coordinate', stat, BGRID_ERROR_NONFINITE_COORDINATE, msg, 'NaN')
    if (rank == nranks - 1) x(2, nl) = xall(2, gid(nl))

    ! A good partition, then a migrate with ncomp differing between ranks (on 2 ranks and more).
    call f%partition(dim, nl, x, gid, nnew, stat, msg)
    if (stat /= BGRID_OK) call fail('partition: '//trim(msg))
    if (nranks > 1) then
      ncomp = merge(1, 2, rank == 0)
      fld = 0
      call f%migrate(ncomp, fld, maxn, stat, msg)
      call expect('ncomp differs', stat, BGRID_ERROR_INVALID_ARGUMENT, msg, 'ncomp')
    end if
    ! migrate with too little room on rank 0 only.
    call f%migrate(dim, x, merge(0, maxn, rank == 0), stat, msg)
    call expect('migrate capacity', stat, BGRID_ERROR_INVALID_ARGUMENT, msg, 'max_out')
    call f%migrate(dim, x, maxn, stat, msg)
    if (stat == BGRID_OK) call f%migrate(1, h, maxn, stat, msg)
    if (stat == BGRID_OK) call f%migrate(1, gid, maxn, stat, msg)
    if (stat /= BGRID_OK) call fail('migrate: '//trim(msg))
    nl = nnew
    call f%halo(dim, nl, maxn, x, gid, nl, h, 1, ng, stat, msg)
    if (stat /= BGRID_OK) call fail('halo: '//trim(msg))

    ! find with room for one pair on rank 0: every rank gets the capacity error, rank 0 the
    ! count it needs, and nothing is written past the one slot.
    pi = -99
    pj = -99
    call f%find(dim, nl, ng, x, gid, nl + ng, h, 1, merge(1, maxn, rank == 0), niac, pi, pj, w, &
                dwdx, cnt, stat, msg)
    call expect('find capacity', stat, BGRID_ERROR_CAPACITY_EXCEEDED, msg, '')
    if (rank == 0) then
      if (niac <= 1) call fail('find capacity: niac is not the required count')
      if (any(pi(2:) /= -99) .or. any(pj(2:) /= -99)) call fail('find wrote past its capacity')
    end if

    ! A repeated id among locals and ghosts.
    if (nl + ng >= 2) then
      g = gid(nl + ng)
      gid(nl + ng) = gid(1)
    end if
    call f%find(dim, nl, ng, x, gid, nl + ng, h, 1, maxn, niac, pi, pj, w, dwdx, cnt, stat, msg)
    if (nl + ng >= 2) gid(nl + ng) = g
    ! Ranks with fewer than two particles had nothing repeated, but they share the error.
    call expect('find repeated id', stat, BGRID_ERROR_INVALID_ARGUMENT, msg, 'global id')

    call f%destroy()
    if (rank == 0) write (*, '(a)') 'fortran errors: every error agreed on every rank'
  end subroutine check_errors

end program bgrid_mpi_fortran_test
