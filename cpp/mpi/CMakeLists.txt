# bgrid_mpi: the pair finder over MPI ranks (partition, migration, halo, find, ghost updates,
# gather), a separate library so that serial users of bgrid need no MPI. Shared (bgrid_mpi,
# libbgrid_mpi.so, on libbgrid.so) and static (bgrid_mpi_static, libbgrid_mpi.a, on libbgrid.a),
# like bgrid itself.
if(NOT BGRID_ENABLE_MPI)
  return()
endif()
find_package(MPI COMPONENTS C)
if(NOT MPI_C_FOUND)
  message(FATAL_ERROR
    "BGRID_ENABLE_MPI is ON, but no MPI for C was found.\n"
    "On Debian or Ubuntu install it with:  apt-get install -y libopenmpi-dev openmpi-bin\n"
    "or configure with -DBGRID_ENABLE_MPI=OFF.")
endif()

add_library(bgrid_mpi_objects OBJECT src/bgrid_mpi.cpp)
target_link_libraries(bgrid_mpi_objects PRIVATE bgrid_warnings bgrid_exact_fp bgrid_native)
# The C bindings only: Open MPI's deprecated C++ bindings would drag libmpi_cxx in.
target_compile_definitions(bgrid_mpi_objects PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

add_library(bgrid_mpi SHARED $<TARGET_OBJECTS:bgrid_mpi_objects>)
add_library(bgrid_mpi_static STATIC $<TARGET_OBJECTS:bgrid_mpi_objects>)
set_target_properties(bgrid_mpi PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(bgrid_mpi_static PROPERTIES OUTPUT_NAME bgrid_mpi)
add_library(bgrid::mpi ALIAS bgrid_mpi)
add_library(bgrid::mpi_static ALIAS bgrid_mpi_static)

foreach(target bgrid_mpi_objects bgrid_mpi bgrid_mpi_static)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # bgrid_mpi.h includes mpi.h and bgrid.h, so both are public.
  target_link_libraries(${target} PUBLIC MPI::MPI_C)
endforeach()
target_link_libraries(bgrid_mpi_objects PUBLIC bgrid_objects)
target_link_libraries(bgrid_mpi PUBLIC bgrid_shared)
target_link_libraries(bgrid_mpi_static PUBLIC bgrid)
