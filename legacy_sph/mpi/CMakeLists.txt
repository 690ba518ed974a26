# shock_tube_mpi and shear_cavity_mpi: the book's program over MPI ranks, with bgrid_mpi (module
# bgrid_mpi, fortran/mpi/) in place of the search. They are the legacy_sph sources with the main
# program, the time integration and the step replaced by this folder's (which spread the
# particles, update the ghosts and gather the fields for rank 0's files) and with the book's
# int_force given one line, the ghost update of the shear tensor between its two pair loops.
# Every other routine is the book's. Built when module bgrid_mpi is.
if(NOT BGRID_FORTRAN_MPI_MODULE)
  return()
endif()

# int_force with the ghost update: written from src/internal_force.f at configure time, so that
# the book's physics has one source. The line goes before the loop that starts with the viscous
# entropy, which is the first to read the tensor of both particles of a pair.
set(_book ${LEGACY_SPH_DIR}/src/internal_force.f)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_book})
file(READ ${_book} _text)
set(_marker "      do i = 1, ntotal\n\nc       Viscous entropy")
string(FIND "${_text}" "${_marker}" _first)
string(FIND "${_text}" "${_marker}" _last REVERSE)
if(_first EQUAL -1 OR NOT _first EQUAL _last)
  message(FATAL_ERROR "legacy_sph/mpi: src/internal_force.f no longer has exactly one loop "
    "starting '${_marker}', before which the ghost update of the shear tensor goes")
endif()
string(REPLACE "${_marker}"
  "c     (legacy_sph/mpi) The ghosts' shear tensor from their owners,\nc     whose sums hold all their pairs:\n\n      if (visc) call dist_tensor(txx, txy, txz, tyy, tyz, tzz)\n\n${_marker}"
  _text "${_text}")
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/internal_force.f)
set(_old "")
if(EXISTS ${_generated})
  file(READ ${_generated} _old)
endif()
if(NOT _old STREQUAL _text)
  file(WRITE ${_generated} "${_text}")
endif()

# legacy_sph_mpi_program(<name> SCENE <scene> [PARAMS ...]): any scene over MPI ranks, with the
# options of legacy_sph_add_program (the tests build the hard cases with it).
set(LEGACY_SPH_MPI_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "legacy_sph/mpi source folder")
set(LEGACY_SPH_MPI_INT_FORCE ${_generated} CACHE INTERNAL "int_force with the ghost update")
function(legacy_sph_mpi_program name)
  set(dir ${LEGACY_SPH_MPI_DIR})
  legacy_sph_add_program(${name} ${ARGN} NNPS 1
    REPLACE sph.f ${dir}/sph.f
            time_integration.f ${dir}/time_integration.f
            single_step.f ${dir}/single_step.f
            internal_force.f ${LEGACY_SPH_MPI_INT_FORCE}
    SOURCES ${dir}/dist.f90 ${dir}/dist_io.f
    LINK bgrid_fortran_mpi MPI::MPI_Fortran)
  target_include_directories(${name} PRIVATE ${dir})
  # dist.f90's module is compiled by each program, so each writes it to a folder of its own.
  set_target_properties(${name} PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules_${name})
endfunction()

legacy_sph_mpi_program(shock_tube_mpi SCENE shock_tube)
legacy_sph_mpi_program(shear_cavity_mpi SCENE shear_cavity)
