c-----------------------------------------------------------------------
      program pair_agreement
c-----------------------------------------------------------------------
c     direct_find and link_list find the same pairs at every step.
c
c     Usage: pair_agreement run.nml  (the namelist of run_config, with
c     steps set).  The state is advanced by time_integration one step
c     per call (the "run more" semantics); before each step and after
c     the last, the virtual particles are placed (when the scene has
c     them) and both searches run on the same coordinates.  The sorted
c     pair lists must be equal, and so the counts per particle and, h
c     being uniform, the kernel values and gradients bit for bit.  The
c     pair count of each step is printed ("step 1: 4935 pairs").
c     Exit status 1 at the first difference.
c-----------------------------------------------------------------------
      implicit none
      include 'param.inc'
      include 'run.inc'
      integer ntotal, itype(maxn), nvirt, step, i, d, k, n1, n2, nall
      double precision x(dim,maxn), vx(dim,maxn), mass(maxn),
     &     rho(maxn), p(maxn), u(maxn), c(maxn), s(maxn), e(maxn),
     &     hsml(maxn), dt
      integer pi1(max_interaction), pj1(max_interaction), c1(maxn),
     &     pi2(max_interaction), pj2(max_interaction), c2(maxn),
     &     o1(max_interaction), o2(max_interaction)
      integer*8 key1(max_interaction), key2(max_interaction)
      double precision w1(max_interaction), w2(max_interaction),
     &     dw1(dim,max_interaction), dw2(dim,max_interaction)
      save x, vx, mass, rho, p, u, c, s, e, hsml, itype, pi1, pj1, c1,
     &     pi2, pj2, c2, o1, o2, key1, key2, w1, w2, dw1, dw2

      call run_config
      if (run_asksteps) then
        write(0,*) 'pair_agreement: the namelist must set steps'
        call exit(2)
      endif
      call part_init
      dt = run_dt
      call input(x, vx, mass, rho, p, u, itype, hsml, ntotal)

      do step = 1, run_steps + 1
        if (step.gt.1) then
          call time_integration(x, vx, mass, rho, p, u, c, s, e, itype,
     &         hsml, ntotal, 1, dt)
        endif
        nvirt = 0
        if (virtual_part) then
          call virt_part(step, ntotal, nvirt, hsml, mass, x, vx, rho,
     &         u, p, itype)
        endif
        nall = ntotal + nvirt
        do i = 2, nall
          if (hsml(i).ne.hsml(1)) then
            write(0,*) 'step', step, ': h is not uniform, particle', i
            call exit(1)
          endif
        enddo

        call direct_find(step, nall, hsml, x, n1, pi1, pj1, w1, dw1, c1)
        call link_list(step, nall, hsml(1), x, n2, pi2, pj2, w2, dw2,
     &       c2)
        write(*,'(a,i0,a,i0,a)') ' step ', step, ': ', n1, ' pairs'

        if (n1.ne.n2) then
          write(0,*) 'step', step, ': direct_find', n1,
     &               ' pairs, link_list', n2
          call exit(1)
        endif
        do i = 1, nall
          if (c1(i).ne.c2(i)) then
            write(0,*) 'step', step, ': particle', i, ' has', c1(i),
     &                 ' and', c2(i), ' pairs'
            call exit(1)
          endif
        enddo
        do k = 1, n1
          if (pi1(k).ge.pj1(k) .or. pi2(k).ge.pj2(k)) then
            write(0,*) 'step', step, ': pair', k, ' is not i < j'
            call exit(1)
          endif
          key1(k) = int(pi1(k),8)*(maxn+1) + pj1(k)
          key2(k) = int(pi2(k),8)*(maxn+1) + pj2(k)
        enddo
        call sort_keys(n1, key1, o1)
        call sort_keys(n2, key2, o2)
        do k = 1, n1
          if (key1(o1(k)).ne.key2(o2(k))) then
            write(0,*) 'step', step, ': sorted pair', k, ' differs:',
     &        pi1(o1(k)), pj1(o1(k)), ' against', pi2(o2(k)), pj2(o2(k))
            call exit(1)
          endif
          if (k.gt.1) then
            if (key1(o1(k)).eq.key1(o1(k-1))) then
              write(0,*) 'step', step, ': pair', pi1(o1(k)),
     &                   pj1(o1(k)), ' found twice'
              call exit(1)
            endif
          endif
          if (w1(o1(k)).ne.w2(o2(k))) then
            write(0,*) 'step', step, ': kernel of pair', pi1(o1(k)),
     &                 pj1(o1(k)), ' differs'
            call exit(1)
          endif
          do d = 1, dim
            if (dw1(d,o1(k)).ne.dw2(d,o2(k))) then
              write(0,*) 'step', step, ': gradient of pair',
     &                   pi1(o1(k)), pj1(o1(k)), ' differs'
              call exit(1)
            endif
          enddo
        enddo
      enddo
      write(*,'(a,i0,a)') ' pair sets agree at all ', run_steps + 1,
     &                    ' searches'
      end

c-----------------------------------------------------------------------
      subroutine sort_keys(n, key, order)
c-----------------------------------------------------------------------
c     Heap sort of an index: key(order(1..n)) ascending.
c-----------------------------------------------------------------------
      implicit none
      integer n, order(n)
      integer*8 key(n)
      integer i, last, t

      do i = 1, n
        order(i) = i
      enddo
      do i = n/2, 1, -1
        call sift(i, n, key, order)
      enddo
      do last = n, 2, -1
        t = order(1)
        order(1) = order(last)
        order(last) = t
        call sift(1, last-1, key, order)
      enddo
      end

c-----------------------------------------------------------------------
      subroutine sift(start, n, key, order)
c-----------------------------------------------------------------------
      implicit none
      integer start, n, order(*)
      integer*8 key(*)
      integer root, child, t

      root = start
10    child = 2*root
      if (child.gt.n) return
      if (child.lt.n) then
        if (key(order(child+1)).gt.key(order(child))) child = child + 1
      endif
      if (key(order(child)).gt.key(order(root))) then
        t = order(root)
        order(root) = order(child)
        order(child) = t
        root = child
        goto 10
      endif
      end
