c-----------------------------------------------------------------------
c     bgrid_dropin.f: what the drop-in direct_find and link_list share.
c
c     Compiled with the program's own param.inc, like the files it
c     serves.  It needs the bgrid C library and the interface include
c     bgrid.fi, and no compiled Fortran module, so any Fortran 2003
c     compiler can build it.
c-----------------------------------------------------------------------
      subroutine bgrid_dropin_find(slot, ntotal, nh, hsml, x, pairs,
     &           niac, pair_i, pair_j, w, dwdx, countiac)
c-----------------------------------------------------------------------
c     The pair search of a drop-in routine, with the legacy pair-list
c     arrays.  One bgrid finder per slot (1 direct_find, 2 link_list)
c     lives from call to call, so its buffers are reused.
c
c     slot     1 for direct_find, 2 for link_list (the message) [in]
c     ntotal   number of particles                           [in]
c     nh       ntotal: one h per particle; 1: hsml(1) for all [in]
c     hsml     smoothing lengths                             [in]
c     x        coordinates                                   [in]
c     pairs    1: pairs and counts only, w and dwdx untouched [in]
c     niac ... the legacy pair list                         [out]
c
c     On overflow it prints the legacy routine's message and stops, as
c     the legacy routine does.  Other failures (a NaN coordinate, an
c     h <= 0) print the library's message, which names the particle,
c     and stop.  The divisions per axis come from the environment
c     variable BGRID_DIVISIONS when it is set ("32" for every axis, or
c     "32,16"); otherwise the library chooses them.  The pairs come in
c     direct_find's order unless the environment variable BGRID_ORDER
c     is "any" (read once, at the first call; see bgrid_dropin_order).
c-----------------------------------------------------------------------
      use, intrinsic :: iso_c_binding
      implicit none
      include 'param.inc'
      include 'bgrid.fi'
      integer slot, ntotal, nh, pairs, niac, pair_i(max_interaction),
     &     pair_j(max_interaction), countiac(maxn)
      double precision hsml(*), x(dim, maxn), w(max_interaction),
     &     dwdx(dim, max_interaction)
      type(c_ptr), save :: finder(2) = [c_null_ptr, c_null_ptr]
      integer(c_int), save :: order = -1
      integer(c_int) status

      if (order .lt. 0) call bgrid_dropin_order(order)
      if (.not. c_associated(finder(slot))) then
        status = bgrid_create(finder(slot))
        if (status .ne. BGRID_OK) then
          print *,' >>> ERROR <<< : bgrid: cannot create a pair finder'
          stop
        endif
        call bgrid_dropin_divisions(finder(slot))
        status = bgrid_set_order(finder(slot), order)
        if (status .ne. BGRID_OK) then
          call bgrid_dropin_message(finder(slot))
          stop
        endif
      endif

      status = bgrid_set_pairs_only(finder(slot), pairs)
      if (status .eq. BGRID_OK) then
        status = bgrid_find(finder(slot), dim, ntotal, x, nh, hsml,
     &       skf, max_interaction, niac, pair_i, pair_j, w, dwdx,
     &       countiac)
      endif

      if (status .eq. BGRID_ERROR_CAPACITY_EXCEEDED) then
        if (slot .eq. 1) then
          print *,' >>> ERROR <<< : Too many interactions'
        else
          print *,' >>> Error <<< : too many interactions'
        endif
        stop
      else if (status .ne. BGRID_OK) then
        call bgrid_dropin_message(finder(slot))
        stop
      endif
      end

c-----------------------------------------------------------------------
      subroutine bgrid_dropin_divisions(finder)
c-----------------------------------------------------------------------
c     Sets the divisions from BGRID_DIVISIONS, if it is set.  One value
c     applies to every axis; dim values apply one to each axis.
c-----------------------------------------------------------------------
      use, intrinsic :: iso_c_binding
      implicit none
      include 'param.inc'
      include 'bgrid.fi'
      type(c_ptr) finder
      character(len=64) text
      integer length, ios, n
      integer(c_int) div(3), status

      call get_environment_variable('BGRID_DIVISIONS', text, length)
      if (length .eq. 0) return
      div = 0
      read (text, *, iostat=ios) div(1:dim)
      n = dim
      if (ios .ne. 0) then
        read (text, *, iostat=ios) div(1)
        n = 1
      endif
      if (ios .ne. 0 .or. length .gt. len(text)) then
        print *,' >>> ERROR <<< : bgrid: BGRID_DIVISIONS = ',
     &       trim(text), ' is not a list of integers'
        stop
      endif
      if (n .eq. 1) then
        div(2) = div(1)
        div(3) = div(1)
      endif
      status = bgrid_set_divisions(finder, dim, div)
      if (status .ne. BGRID_OK) then
        call bgrid_dropin_message(finder)
        stop
      endif
      end

c-----------------------------------------------------------------------
      subroutine bgrid_dropin_order(order)
c-----------------------------------------------------------------------
c     The pair order from BGRID_ORDER: unset, empty or "canonical" give
c     direct_find's order (i, then j ascending), which keeps the files
c     byte-identical to the legacy code's; "any" lets the library write
c     the same pairs in the order it finds fastest, so that the sums
c     over the pairs round differently in the last bits.  Any other
c     value stops, naming the variable and the values it takes.
c
c     order    BGRID_ORDER_CANONICAL or BGRID_ORDER_ANY         [out]
c-----------------------------------------------------------------------
      use, intrinsic :: iso_c_binding
      implicit none
      include 'bgrid.fi'
      integer(c_int) order
      character(len=64) text
      integer length

      call get_environment_variable('BGRID_ORDER', text, length)
      order = BGRID_ORDER_CANONICAL
      text = adjustl(text)
      if (length .le. len(text)) then
        if (text .eq. ' ' .or. text .eq. 'canonical') return
        if (text .eq. 'any') then
          order = BGRID_ORDER_ANY
          return
        endif
      endif
      print *,' >>> ERROR <<< : bgrid: BGRID_ORDER = ', trim(text),
     &     ' is not canonical or any'
      stop
      end

c-----------------------------------------------------------------------
      subroutine bgrid_dropin_message(finder)
c-----------------------------------------------------------------------
c     Prints the library's message for the finder's last failed call.
c-----------------------------------------------------------------------
      use, intrinsic :: iso_c_binding
      implicit none
      include 'bgrid.fi'
      type(c_ptr) finder
      character(kind=c_char), pointer :: chars(:)
      character(len=256) text
      integer k

      text = ' '
      call c_f_pointer(bgrid_last_error(finder), chars, [len(text)])
      do k = 1, len(text)
        if (chars(k) .eq. c_null_char) exit
        text(k:k) = chars(k)
      enddo
      print *,' >>> ERROR <<< : bgrid: ', trim(text)
      end

c-----------------------------------------------------------------------
      subroutine bgrid_dropin_stats(itimestep, ntotal, niac, countiac)
c-----------------------------------------------------------------------
c     The legacy statistics of interactions per particle, printed under
c     the legacy condition: every print_step steps when int_stat.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      integer itimestep, ntotal, niac, countiac(maxn)
      integer i, sumiac, maxiac, miniac, noiac, maxp, minp

      if (mod(itimestep,print_step).ne.0 .or. .not. int_stat) return

      sumiac = 0
      maxiac = 0
      miniac = 1000
      noiac  = 0
      maxp = 0
      minp = 0
      do i = 1, ntotal
        sumiac = sumiac + countiac(i)
        if (countiac(i).gt.maxiac) then
          maxiac = countiac(i)
          maxp = i
        endif
        if (countiac(i).lt.miniac) then
          miniac = countiac(i)
          minp = i
        endif
        if (countiac(i).eq.0) noiac = noiac + 1
      enddo

      print *,' >> Statistics: interactions per particle:'
      print *,'**** Particle:',maxp, ' maximal interactions:',maxiac
      print *,'**** Particle:',minp, ' minimal interactions:',miniac
      print *,'**** Average :',real(sumiac)/real(ntotal)
      print *,'**** Total pairs : ',niac
      print *,'**** Particles with no interactions:',noiac
      end
