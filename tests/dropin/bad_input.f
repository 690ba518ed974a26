c-----------------------------------------------------------------------
      program bad_input
c-----------------------------------------------------------------------
c     Calls the drop-in direct_find or link_list with one bad value, as
c     named by the command-line argument: nan, inf (a coordinate of
c     particle 3), negative_h (particle 4), zero_h_link_list, or valid.
c     The drop-in must print the library's message and stop.
c-----------------------------------------------------------------------
      use, intrinsic :: ieee_arithmetic
      implicit none
      include 'param.inc'
      integer niac, pair_i(max_interaction), pair_j(max_interaction),
     &     countiac(maxn), i
      double precision x(dim, maxn), hsml(maxn), w(max_interaction),
     &     dwdx(dim, max_interaction)
      character(len=32) what

      call get_command_argument(1, what)
      do i = 1, 5
        x(1, i) = 0.1d0*i
        x(2, i) = 0.0d0
        hsml(i) = 0.1d0
      enddo
      if (what .eq. 'nan') x(2, 3) = ieee_value(x(2, 3),
     &     ieee_quiet_nan)
      if (what .eq. 'inf') x(2, 3) = ieee_value(x(2, 3),
     &     ieee_positive_inf)
      if (what .eq. 'negative_h') hsml(4) = -0.1d0
      if (what .eq. 'zero_h_link_list') then
        call link_list(1, 5, 0.0d0, x, niac, pair_i, pair_j, w, dwdx,
     &       countiac)
      else
        call direct_find(1, 5, hsml, x, niac, pair_i, pair_j, w, dwdx,
     &       countiac)
      endif
      print '(a,i0)', ' pairs: ', niac
      end
