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

# The drop-in direct_find and link_list (fortran/dropin/) are sources, not a library: a program
# compiles them with its own param.inc in place of its direct_find.f and link_list.f. They need
# the C library and bgrid.fi only; bgrid_dropin carries both.
set(BGRID_DROPIN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/dropin CACHE INTERNAL "bgrid drop-in folder")
add_library(bgrid_dropin INTERFACE)
target_include_directories(bgrid_dropin INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bgrid_dropin INTERFACE bgrid stdc++)
