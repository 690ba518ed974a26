# legacy_sph: a Liu & Liu style SPH code in fixed-form Fortran 77, with its scenes.
