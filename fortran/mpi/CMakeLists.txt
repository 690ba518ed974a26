# Module bgrid_mpi: bgrid_mpi (the distributed finder, cpp/mpi/) for Fortran, beside module
# bgrid, whose status codes it shares. Built when bgrid_mpi is (BGRID_ENABLE_MPI), module bgrid
# is, and the MPI has the mpi_f08 module for this Fortran compiler (the module accepts both
# type(MPI_Comm) and the integer handles of 'use mpi'). bgrid_mpi.mod is installed beside
# bgrid.mod.
if(NOT TARGET bgrid_mpi OR NOT BGRID_FORTRAN_MODULE)
  set(BGRID_FORTRAN_MPI_MODULE FALSE CACHE INTERNAL "module bgrid_mpi is built")
  return()
endif()
find_package(MPI COMPONENTS Fortran)
if(NOT MPI_Fortran_FOUND OR NOT MPI_Fortran_HAVE_F08_MODULE)
  message(WARNING "bgrid_mpi is built, but no MPI for Fortran with the mpi_f08 module was found "
    "for ${CMAKE_Fortran_COMPILER}, so module bgrid_mpi is not (on Debian: apt-get install -y "
    "libopenmpi-dev).")
  set(BGRID_FORTRAN_MPI_MODULE FALSE CACHE INTERNAL "module bgrid_mpi is built")
  return()
endif()
set(BGRID_FORTRAN_MPI_MODULE TRUE CACHE INTERNAL "module bgrid_mpi is built")
# The programs over MPI (legacy_sph/mpi/) and the tests link it from their own folders.
set_target_properties(MPI::MPI_Fortran PROPERTIES IMPORTED_GLOBAL TRUE)

add_library(bgrid_fortran_mpi_objects OBJECT bgrid_mpi.f90)
target_link_libraries(bgrid_fortran_mpi_objects PRIVATE bgrid_warnings MPI::MPI_Fortran)
# bgrid_mpi.f90 uses module bgrid, so bgrid.mod must be written first.
target_link_libraries(bgrid_fortran_mpi_objects PRIVATE bgrid_fortran_objects)

foreach(kind static shared)
  if(kind STREQUAL static)
    set(target bgrid_fortran_mpi)
    add_library(${target} STATIC $<TARGET_OBJECTS:bgrid_fortran_mpi_objects>)
    set_target_properties(${target} PROPERTIES EXPORT_NAME fortran_mpi_static)
    target_link_libraries(${target} PUBLIC bgrid_fortran bgrid_mpi_static)
  else()
    set(target bgrid_fortran_mpi_shared)
    add_library(${target} SHARED $<TARGET_OBJECTS:bgrid_fortran_mpi_objects>)
    set_target_properties(${target} PROPERTIES EXPORT_NAME fortran_mpi
      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
    target_link_libraries(${target} PUBLIC bgrid_fortran_shared bgrid_mpi)
  endif()
  set_target_properties(${target} PROPERTIES OUTPUT_NAME bgrid_fortran_mpi
    LINKER_LANGUAGE Fortran)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${BGRID_FORTRAN_MODULE_DIR}>
    $<INSTALL_INTERFACE:${BGRID_FORTRAN_MODULE_INSTALL_DIR}>)
  # A program that uses module bgrid_mpi uses MPI's Fortran module itself, so an installed
  # bgrid leaves MPI for Fortran to it (mpif90, or MPI::MPI_Fortran of its own find_package).
  target_link_libraries(${target} PUBLIC $<BUILD_INTERFACE:MPI::MPI_Fortran>)
endforeach()
add_library(bgrid::fortran_mpi ALIAS bgrid_fortran_mpi_shared)
add_library(bgrid::fortran_mpi_static ALIAS bgrid_fortran_mpi)
