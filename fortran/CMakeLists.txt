# The Fortran side of bgrid: module bgrid (ISO_C_BINDING), the compiler-neutral interface include
# bgrid.fi that the module and the F77 drop-in share, and the drop-in sources.

# Module bgrid's finder is a derived type with type-bound procedures, whose passed-object dummy
# is polymorphic (class(bgrid_finder)) as the standard requires of an extensible type. flang-new
# 16 (Debian's flang-16) stops at the first such dummy with "not yet implemented: support for
# polymorphic types". The compiler itself is asked, so that any compiler that can build the
# module does; one that cannot still gets the C library, bgrid.fi and the drop-in, which need no
# module, and the package says that bgrid::fortran is missing and why.
include(CheckFortranSourceCompiles)
check_fortran_source_compiles([=[
module bgrid_probe
  implicit none
  type :: probe
    integer :: n = 0
  contains
    procedure :: bump
  end type probe
contains
  subroutine bump(this)
    class(probe), intent(inout) :: this
    this%n = this%n + 1
  end subroutine bump
end module bgrid_probe
program main
  use bgrid_probe
  type(probe) :: p
  call p%bump()
  print *, p%n
end program main
]=] BGRID_FORTRAN_POLYMORPHIC SRC_EXT f90)
if(BGRID_FORTRAN_POLYMORPHIC)
  set(BGRID_FORTRAN_MODULE TRUE CACHE INTERNAL "module bgrid is built")
else()
  set(BGRID_FORTRAN_MODULE FALSE CACHE INTERNAL "module bgrid is built")
  message(WARNING "${CMAKE_Fortran_COMPILER_ID} ${CMAKE_Fortran_COMPILER_VERSION} cannot compile "
    "a polymorphic passed-object dummy argument (class(...)), so module bgrid (bgrid::fortran, "
    "bgrid.mod) is not built. The C library, bgrid.fi and the drop-in are.")
endif()

# bgrid.mod goes to a folder named after the compiler that wrote it (a .mod is compiler-specific).
set(BGRID_FORTRAN_MODULE_INSTALL_DIR
  ${CMAKE_INSTALL_INCLUDEDIR}/bgrid/${CMAKE_Fortran_COMPILER_ID}-${CMAKE_Fortran_COMPILER_VERSION}
  CACHE INTERNAL "where bgrid.mod is installed")

# The module is compiled once (bgrid.mod has one producer) and packed into both libraries.
if(BGRID_FORTRAN_MODULE)
  add_library(bgrid_fortran_objects OBJECT bgrid.f90)
  target_include_directories(bgrid_fortran_objects PUBLIC
    $<BUILD_INTERFACE:${BGRID_FORTRAN_MODULE_DIR}>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
  target_link_libraries(bgrid_fortran_objects PRIVATE bgrid_warnings)

  # The C++ runtime is linked explicitly, because a Fortran program is linked by gfortran.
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
endif()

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

# Module bgrid_mpi, the distributed finder for Fortran (with BGRID_ENABLE_MPI).
add_subdirectory(mpi)
