! A small param.inc for the drop-in's bad-input test program.
      integer dim, maxn, max_interaction
      parameter (dim = 2, maxn = 10, max_interaction = 100)
      integer skf, print_step
      parameter (skf = 1, print_step = 100)
      logical int_stat
      parameter (int_stat = .true.)
