# The Fortran side of bgrid: module bgrid (ISO_C_BINDING) and the compiler-neutral interface
# include bgrid.fi that the module and the F77 drop-in share.
add_library(bgrid_fortran STATIC
  bgrid.f90)
add_library(bgrid::fortran ALIAS bgrid_fortran)
target_include_directories(bgrid_fortran PUBLIC
  $<BUILD_INTERFACE:${BGRID_FORTRAN_MODULE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(bgrid_fortran
  PUBLIC bgrid
  PRIVATE bgrid_warnings)
# The C++ runtime is linked explicitly, because a Fortran program is linked by gfortran.
target_link_libraries(bgrid_fortran PUBLIC stdc++)
