! Module bgrid_mpi from an installed bgrid, with 'use mpi' (an integer communicator): 10
! particles 1 apart on a line, with h = 0.6 and skf = 1 (reach 1.2), spread over the ranks. The
! pairs are the 9 of neighbours; each is counted on the rank of its lower global id, which the
! list puts first. Prints "consumer ok" on rank 0, or stops with a non-zero status.
program consumer
  use mpi
  use bgrid_mpi
  implicit none
  integer, parameter :: n_all = 10, maxn = n_all, maxp = 100
  type(bgrid_mpi_finder) :: f
  double precision :: x(1, maxn), h(maxn), w(maxp), dwdx(1, maxp)
  integer :: gid(maxn), pi(maxp), pj(maxp), cnt(maxn)
  integer :: ierr, rank, nranks, n, n_new, ng, niac, k, mine, total, g

  call MPI_Init(ierr)
  call MPI_Comm_rank(MPI_COMM_WORLD, rank, ierr)
  call MPI_Comm_size(MPI_COMM_WORLD, nranks, ierr)
  n = 0
  do g = 1, n_all
    if (mod(g, nranks) == rank) then
      n = n + 1
      gid(n) = g
      x(1, n) = dble(g)
      h(n) = 0.6d0
    end if
  end do
  call f%create(MPI_COMM_WORLD)
  call f%partition(1, n, x, gid, n_new)
  call f%migrate(1, x, maxn)
  call f%migrate(1, h, maxn)
  call f%migrate(1, gid, maxn)
  n = n_new
  call f%halo(1, n, maxn, x, gid, n, h, 1, ng)
  call f%find(1, n, ng, x, gid, n + ng, h, 1, maxp, niac, pi, pj, w, dwdx, cnt)
  mine = 0
  do k = 1, niac
    if (pi(k) <= n) mine = mine + 1
  end do
  call MPI_Allreduce(mine, total, 1, MPI_INTEGER, MPI_SUM, MPI_COMM_WORLD, ierr)
  call f%destroy()
  call MPI_Finalize(ierr)
  if (total /= n_all - 1) then
    write (*, '(a,i0,a)') 'consumer: ', total, ' pairs instead of 9'
    error stop 1
  end if
  if (rank == 0) write (*, '(a)') 'consumer ok'
end program consumer
