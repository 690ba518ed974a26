# The C++ core of bgrid and its C API, as a static library (bgrid) and a shared one
# (bgrid_shared, libbgrid.so), both built from the same objects.
configure_file(include/bgrid/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/bgrid/version.h @ONLY)

add_library(bgrid_objects OBJECT
  src/version.cpp
  src/simd_isa.cpp
  src/kernel.cpp
  src/grid_layout.cpp
  src/bounding_grid.cpp
  src/canonical_rows.cpp
  src/pair_finder.cpp
  src/output_slots.cpp
  src/pipelined_search.cpp
  src/run_grid.cpp
  src/run_search.cpp
  src/work_split.cpp
  src/c_api.cpp)
target_link_libraries(bgrid_objects PRIVATE bgrid_warnings bgrid_exact_fp bgrid_native)
# sqrt without errno lets the kernel batches vectorise; it does not change any result (sqrt is
# correctly rounded either way, and no argument is negative).
target_compile_options(bgrid_objects PRIVATE -fno-math-errno)
if(NOT BGRID_ENABLE_OPENMP)
  # Without OpenMP the parallel regions run on one thread; their pragmas are ignored on purpose.
  target_compile_options(bgrid_objects PRIVATE -Wno-unknown-pragmas)
endif()

add_library(bgrid STATIC $<TARGET_OBJECTS:bgrid_objects>)
add_library(bgrid_shared SHARED $<TARGET_OBJECTS:bgrid_objects>)
set_target_properties(bgrid_shared PROPERTIES
  OUTPUT_NAME bgrid
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# The package's names (BgridInstall.cmake), for projects that add this tree as a subdirectory.
add_library(bgrid::bgrid ALIAS bgrid_shared)
add_library(bgrid::bgrid_static ALIAS bgrid)

foreach(target bgrid_objects bgrid bgrid_shared)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
endforeach()

# Eigen and OpenMP are implementation details: no public header includes them, so users of the
# library need neither. The OpenMP runtime is linked into the shared library; users of the static
# library link it by name (in the build tree through the OpenMP target).
target_link_libraries(bgrid_objects PRIVATE Eigen3::Eigen)
if(BGRID_ENABLE_OPENMP)
  target_link_libraries(bgrid_objects PRIVATE OpenMP::OpenMP_CXX)
  target_link_libraries(bgrid_shared PRIVATE OpenMP::OpenMP_CXX)
  target_link_libraries(bgrid INTERFACE
    $<BUILD_INTERFACE:OpenMP::OpenMP_CXX> $<INSTALL_INTERFACE:${OpenMP_CXX_LIB_NAMES}>)
endif()
