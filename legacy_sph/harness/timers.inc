! timers.inc: wall-clock time per part of the computation (our
! addition), accumulated by part_start/part_stop and part_to/part_end
! (part_timers.f) and printed by part_report at the end of a run.
!
! Parts: the neighbour search, the density, the internal forces, one
! part per effect that a scene can switch on, and the whole run.
      integer npart
      parameter (npart = 11)
      integer t_search, t_density, t_intforce, t_virtual, t_visc
      parameter (t_search = 1, t_density = 2, t_intforce = 3)
      parameter (t_virtual = 4, t_visc = 5)
      integer t_artvisc, t_exforce, t_hsml, t_artheat, t_avvel, t_total
      parameter (t_artvisc = 6, t_exforce = 7, t_hsml = 8)
      parameter (t_artheat = 9, t_avvel = 10, t_total = 11)
! part_sum(k)    seconds accumulated in part k
! part_t0(k)     clock count when part k was last started
! part_now       the part part_to started, while it runs (0: none)
      double precision part_sum(npart)
      integer*8 part_t0(npart)
      integer part_now
      common /sphtim/ part_sum, part_t0, part_now
