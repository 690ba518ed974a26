# The Fortran side of bgrid: module bgrid (ISO_C_BINDING), the compiler-neutral interface include
# bgrid.fi that the module and the F77 drop-in share, and the drop-in sources.

# The module is compiled once (bgrid.mod has one producer) and packed into both libraries.
add_library(bgrid_fortran_objects OBJECT bgrid.f90)
target_include_directories(bgrid_fortran_objects PUBLIC
  $<BUILD_INTERFACE:${BGRID_FORTRAN_MODULE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(bgrid_fortran_objects PRIVATE bgrid_warnings)

# The C++ runtime is linked explicitly, because a Fortran program is linked by gfortran.
set(BGRID_FORTRAN_MODULE_INSTALL_DIR
  ${CMAKE_INSTALL_INCLUDEDIR}/bgrid/${CMAKE_Fortran_COMPILER_ID}-${CMAKE_Fortran_COMPILER_VERSION}
  CACHE INTERNAL "where bgrid.mod is installed")
foreach(kind static shared)
  if(kind STREQUAL static)
    set(target bgrid_fortran)
    set(core bgrid)
    add_library(${target} STATIC $<TARGET_OBJECTS:bgrid_fortran_objects>)
    set_target_properties(${target} PROPERTIES EXPORT_NAME fortran_static)
  else()
    set(target bgrid_fortran_shared)
    set(core bgrid_shared)
    add_library(${target} SHARED $<TARGET_OBJECTS:bgrid_fortran_objects>)
    set_target_properties(${target} PROPERTIES EXPORT_NAME fortran
      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
  set_target_properties(${target} PROPERTIES OUTPUT_NAME bgrid_fortran LINKER_LANGUAGE Fortran)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${BGRID_FORTRAN_MODULE_DIR}>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${BGRID_FORTRAN_MODULE_INSTALL_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bgrid>)
  target_link_libraries(${target} PUBLIC ${core} stdc++)
endforeach()
# The package's names (BgridInstall.cmake), for projects that add this tree as a subdirectory.
add_library(bgrid::fortran ALIAS bgrid_fortran_shared)
add_library(bgrid::fortran_static ALIAS bgrid_fortran)

# The drop-in direct_find and link_list (fortran/dropin/) are sources, not a library: a program
# compiles them with its own param.inc in place of its direct_find.f and link_list.f. They need
# the C library and bgrid.fi only; bgrid_dropin carries both.
set(BGRID_DROPIN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/dropin CACHE INTERNAL "bgrid drop-in folder")
add_library(bgrid_dropin INTERFACE)
set_target_properties(bgrid_dropin PROPERTIES EXPORT_NAME dropin)
add_library(bgrid::dropin ALIAS bgrid_dropin)
target_include_directories(bgrid_dropin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bgrid>)
target_link_libraries(bgrid_dropin INTERFACE bgrid stdc++)
