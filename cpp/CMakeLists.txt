# The C++ core of bgrid and its C API.
configure_file(include/bgrid/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/bgrid/version.h @ONLY)

add_library(bgrid STATIC
  src/version.cpp
  src/simd_isa.cpp
  src/kernel.cpp
  src/grid_layout.cpp
  src/bounding_grid.cpp
  src/pair_finder.cpp
  src/work_split.cpp
  src/c_api.cpp)
add_library(bgrid::bgrid ALIAS bgrid)
target_include_directories(bgrid PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(bgrid PUBLIC cxx_std_17)
target_link_libraries(bgrid
  PUBLIC Eigen3::Eigen
  PRIVATE bgrid_warnings bgrid_exact_fp bgrid_native)
# sqrt without errno lets the kernel batches vectorise; it does not change any result (sqrt is
# correctly rounded either way, and no argument is negative).
target_compile_options(bgrid PRIVATE -fno-math-errno)
if(BGRID_ENABLE_OPENMP)
  target_link_libraries(bgrid PUBLIC OpenMP::OpenMP_CXX)
else()
  # Without OpenMP the parallel regions run on one thread; their pragmas are ignored on purpose.
  target_compile_options(bgrid PRIVATE -Wno-unknown-pragmas)
endif()
