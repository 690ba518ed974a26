! dist.inc: the state of the distributed run (legacy_sph/mpi/), after
! param.inc.  Written with '!' comments and no continued statement,
! like param.inc, so that fixed-form and free-form sources include it.
!
! Every particle has its global id: the real particles 1..dist_nreal
! as the book's input numbers them, the cavity's virtual particles
! dist_nreal+1..dist_nreal+dist_nvirt as virt_part numbers them, so
! that the ids are the one-process indices.  A rank's arrays hold its
! own particles in increasing id (so its real particles come first),
! then the ghosts of the last halo:
!
!   1..dist_nlr              real particles of this rank
!   dist_nlr+1..dist_nl      virtual particles of this rank
!   dist_nl+1..dist_nl+dist_ng   ghosts (copies of other ranks')
!
! dist_rank, dist_size   this rank (0-based) and the number of ranks
! dist_every   steps between two partitions (migrations), >= 1
! dist_vplaced .true. once the virtual particles are in the set
! dist_gid     the global id of every slot
      integer dist_rank, dist_size, dist_nreal, dist_nvirt
      integer dist_nl, dist_nlr, dist_ng, dist_every
      logical dist_vplaced
      integer dist_gid(maxn)
      common /sphdst/ dist_rank, dist_size, dist_nreal, dist_nvirt
      common /sphdst/ dist_nl, dist_nlr, dist_ng, dist_every
      common /sphdst/ dist_vplaced
      common /sphdsg/ dist_gid
