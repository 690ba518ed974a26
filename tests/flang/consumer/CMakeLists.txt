# A flang program that finds an installed bgrid with find_package: legacy_sph's shock tube with
# the drop-in from the install in place of its direct_find.f and link_list.f, compiled with
# legacy_sph's sources and the flang tree's param.inc (LEGACY_SPH_DIR, PARAM_INC_DIR).
cmake_minimum_required(VERSION 3.16)
project(flang_consumer LANGUAGES Fortran)
find_package(bgrid 0.1 REQUIRED)

# The package offers the module exactly when the install holds it.
if(bgrid_FORTRAN_MODULE AND NOT TARGET bgrid::fortran)
  message(FATAL_ERROR "bgrid_FORTRAN_MODULE is on, but there is no bgrid::fortran")
elseif(NOT bgrid_FORTRAN_MODULE AND TARGET bgrid::fortran)
  message(FATAL_ERROR "bgrid_FORTRAN_MODULE is off, but bgrid::fortran exists")
endif()

file(STRINGS ${LEGACY_SPH_DIR}/sources.txt lines)
set(sources "")
foreach(line IN LISTS lines)
  if(line MATCHES "^#" OR line MATCHES "/(direct_find|link_list)\\.f$")
    continue()
  endif()
  list(APPEND sources ${LEGACY_SPH_DIR}/${line})
endforeach()
add_executable(shock_tube ${sources} ${bgrid_DROPIN_SOURCES})
target_include_directories(shock_tube PRIVATE ${PARAM_INC_DIR} ${LEGACY_SPH_DIR}/src
                                              ${LEGACY_SPH_DIR}/harness)
target_compile_options(shock_tube PRIVATE -O2 -ffp-contract=off)
target_link_libraries(shock_tube PRIVATE bgrid::dropin)
