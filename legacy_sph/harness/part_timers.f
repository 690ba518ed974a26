c-----------------------------------------------------------------------
c     Wall-clock timers per part of the computation (our addition).
c
c     part_init             zero every timer (call once, at start)
c     part_start(k)         start timer k
c     part_stop(k)          stop timer k, adding the time since start
c     part_to(k)            stop the part that part_to started last, if
c                           it still runs, and start part k
c     part_end              stop the part that part_to started last
c     part_report           print the table of the parts
c     part_effects          print which effects the scene switches on
c
c     The parts are numbered in timers.inc.  The clock is system_clock
c     with 64-bit counts (nanosecond resolution on Linux), so that the
c     short calls of the small scenes are still measured.
c-----------------------------------------------------------------------
      subroutine part_init
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'
      integer k

      do k = 1, npart
        part_sum(k) = 0.d0
        part_t0(k) = 0
      enddo
      part_now = 0
      end

c-----------------------------------------------------------------------
      subroutine part_start(k)
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'
      integer k

      call system_clock(part_t0(k))
      end

c-----------------------------------------------------------------------
      subroutine part_stop(k)
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'
      integer k
      integer*8 now, rate

      call system_clock(now, rate)
      part_sum(k) = part_sum(k) + dble(now - part_t0(k))/dble(rate)
      end

c-----------------------------------------------------------------------
      subroutine part_to(k)
c-----------------------------------------------------------------------
c     One call between two parts of single_step instead of a stop and a
c     start: the parts follow one another there.
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'
      integer k

      call part_end
      call part_start(k)
      part_now = k
      end

c-----------------------------------------------------------------------
      subroutine part_end
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'

      if (part_now.ne.0) call part_stop(part_now)
      part_now = 0
      end

c-----------------------------------------------------------------------
      subroutine part_report
c-----------------------------------------------------------------------
c     One line per part, "  time: <part> <seconds> s", in a fixed
c     format that scripts can parse.  Only the parts that the scene
c     evaluates are listed.  "rest" is the whole run minus the listed
c     parts (the leap-frog updates, the output files, the statistics);
c     "total" is the wall time spent in time_integration.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'timers.inc'
      double precision rest

      rest = part_sum(t_total)
      write(*,*)
      write(*,'(a)') '  Wall time per part of the run:'
      call part_line('neighbour_search', t_search, rest)
      call part_line('density', t_density, rest)
      call part_line('internal_force', t_intforce, rest)
      if (virtual_part) call part_line('virtual_particles', t_virtual,
     &                                 rest)
      if (visc) call part_line('viscosity', t_visc, rest)
      if (visc_artificial) call part_line('artificial_viscosity',
     &                                    t_artvisc, rest)
      if (ex_force) call part_line('external_force', t_exforce, rest)
      if (sle.ne.0) call part_line('smoothing_length', t_hsml, rest)
      if (heat_artificial) call part_line('artificial_heat',
     &                                    t_artheat, rest)
      if (average_velocity) call part_line('average_velocity', t_avvel,
     &                                     rest)
      call time_line('rest', rest)
      call time_line('total', part_sum(t_total))
      end

c-----------------------------------------------------------------------
      subroutine part_line(name, k, rest)
c-----------------------------------------------------------------------
c     Print the line of part k and take its time off the rest.
c-----------------------------------------------------------------------
      implicit none
      include 'timers.inc'
      character*(*) name
      integer k
      double precision rest

      call time_line(name, part_sum(k))
      rest = rest - part_sum(k)
      end

c-----------------------------------------------------------------------
      subroutine time_line(name, seconds)
c-----------------------------------------------------------------------
      implicit none
      character*(*) name
      double precision seconds
      character*22 field

c     Through a character*22 variable, because an A22 edit descriptor
c     would right-justify a shorter name.
      field = name
      write(*,100) field, seconds
100   format(2x,'time: ',a,f14.6,' s')
      end

c-----------------------------------------------------------------------
      subroutine part_effects
c-----------------------------------------------------------------------
c     Print, one line each, the neighbour search, the density method and
c     every effect with "on" or "off", as the scene's param.inc sets
c     them.  single_step evaluates exactly the effects listed "on".
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'

      if (nnps.eq.1) then
        write(*,'(a)') '  search: direct_find'
      else if (nnps.eq.2) then
        write(*,'(a)') '  search: link_list'
      else
        write(*,'(a)') '  search: tree_search'
      endif
      if (summation_density) then
        if (nor_density) then
          write(*,'(a)') '  density: summation, normalised'
        else
          write(*,'(a)') '  density: summation'
        endif
      else
        write(*,'(a)') '  density: continuity'
      endif
      call effect_line('virtual_particles', virtual_part)
      call effect_line('viscosity', visc)
      call effect_line('artificial_viscosity', visc_artificial)
      call effect_line('external_force', ex_force)
      call effect_line('self_gravity', ex_force .and. self_gravity)
      call effect_line('smoothing_length', sle.ne.0)
      call effect_line('artificial_heat', heat_artificial)
      call effect_line('average_velocity', average_velocity)
      end

c-----------------------------------------------------------------------
      subroutine effect_line(name, on)
c-----------------------------------------------------------------------
      implicit none
      character*(*) name
      logical on
      character*22 field

      field = name
      if (on) then
        write(*,100) field, 'on'
      else
        write(*,100) field, 'off'
      endif
100   format(2x,'effect: ',a,a)
      end
