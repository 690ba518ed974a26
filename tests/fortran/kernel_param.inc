! The legacy kernel.f compiled for 2-D, cubic spline: the bit reference of the Fortran tests.
      integer dim, skf
      parameter (dim = 2, skf = 1)
      double precision pi
      parameter (pi = 3.14159265358979323846)
