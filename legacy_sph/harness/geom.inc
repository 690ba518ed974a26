! geom.inc: the limits of the link_list grid (our addition).  The scene
! generator fills them with the scene's bounding box, widened by a
! margin that the particles do not leave during the run.  The original
! took the fixed +-10 range of param.inc instead, which makes a single
! cell of the 1 mm cavity (see legacy_sph/README.md).
!
! geo_min(d), geo_max(d)  lower and upper limit in direction d
      double precision geo_min(3), geo_max(3)
      common /sphgeo/ geo_min, geo_max
