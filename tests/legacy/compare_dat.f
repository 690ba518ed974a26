c-----------------------------------------------------------------------
      program compare_dat
c-----------------------------------------------------------------------
c     Usage: compare_dat <file a> <file b> <rtol> <atol>
c
c     The two output files have the same records: every record has the
c     same number of fields, and every pair of numbers a, b satisfies
c     |a - b| <= atol + rtol*max(|a|,|b|).  Used where
c     the pair order, and with it the rounding of the sums, differs
c     between two runs (direct_find against link_list); atol covers the
c     values that are round-off themselves.  Prints the largest
c     |a - b|/(atol + rtol*max(|a|,|b|)); exit status 1 when over 1.
c-----------------------------------------------------------------------
      implicit none
      character*256 fa, fb, arg
      character*400 la, lb
      integer ia, ib, ios, nrec, na, nb, k
      double precision rtol, atol, worst, va(16), vb(16), dif

      call get_command_argument(1, fa)
      call get_command_argument(2, fb)
      call get_command_argument(3, arg)
      read(arg,*,iostat=ios) rtol
      if (ios.ne.0) call cfail('usage: compare_dat a b rtol atol')
      call get_command_argument(4, arg)
      read(arg,*,iostat=ios) atol
      if (ios.ne.0) call cfail('usage: compare_dat a b rtol atol')
      open(1, file=fa, status='old', iostat=ios)
      if (ios.ne.0) call cfail('cannot open '//trim(fa))
      open(2, file=fb, status='old', iostat=ios)
      if (ios.ne.0) call cfail('cannot open '//trim(fb))
      worst = 0.d0
      nrec = 0
10    read(1,'(a)',iostat=ia) la
      read(2,'(a)',iostat=ib) lb
      if (ia.ne.0 .or. ib.ne.0) then
        if (ia.eq.ib) goto 20
        call cfail('the files have different lengths')
      endif
      nrec = nrec + 1
      call fields(la, va, na)
      call fields(lb, vb, nb)
      if (na.ne.nb) call cfail('records with different field counts')
      do k = 1, na
        dif = abs(va(k) - vb(k))/
     &        (atol + rtol*max(abs(va(k)), abs(vb(k))))
        worst = max(worst, dif)
      enddo
      goto 10
20    write(*,'(a,i0,a,es10.3)') ' compare_dat: ', nrec,
     &  ' records, largest difference in tolerances ', worst
      if (nrec.eq.0) call cfail('empty files')
      if (worst.gt.1.d0) call cfail('difference over the tolerance')
      end

      subroutine fields(line, v, n)
c     Read up to 16 numbers of a record; n is how many it holds.
      implicit none
      character*(*) line
      double precision v(16)
      integer n, ios, k
      do n = 16, 1, -1
        read(line,*,iostat=ios) (v(k), k = 1, n)
        if (ios.eq.0) return
      enddo
      n = 0
      end

      subroutine cfail(msg)
      implicit none
      character*(*) msg
      write(0,'(a)') ' compare_dat: '//msg
      call exit(1)
      end
