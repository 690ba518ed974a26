# A project that adds bgrid's source tree with add_subdirectory and links the package's targets,
# bgrid::bgrid (C++) and bgrid::fortran (module bgrid), into two small programs. The driver
# (../subdirectory_consumer.cmake) configures it with GoogleTest and nanoflann hidden, so that it
# fails if bgrid, not being the top-level project, still builds its tests or benchmarks.
cmake_minimum_required(VERSION 3.25)
project(bgrid_subdirectory_consumer LANGUAGES CXX Fortran)

if(NOT BGRID_SOURCE_DIR)
  message(FATAL_ERROR "set BGRID_SOURCE_DIR to bgrid's source tree")
endif()
add_subdirectory(${BGRID_SOURCE_DIR} bgrid)

# Tests and benchmarks are off by default here, and nothing looked for what only they need.
foreach(option BGRID_BUILD_TESTS BGRID_BUILD_BENCHMARKS)
  if(${option})
    message(FATAL_ERROR "${option} is ${${option}} in a project that adds bgrid as a subdirectory")
  endif()
endforeach()
if(TARGET GTest::gtest OR TARGET nanoflann::nanoflann OR DEFINED BGRID_GNUPLOT)
  message(FATAL_ERROR "bgrid looked for a dependency of its tests or benchmarks")
endif()

add_executable(subdirectory_consumer_cxx consumer.cpp)
target_link_libraries(subdirectory_consumer_cxx PRIVATE bgrid::bgrid)

add_executable(subdirectory_consumer_fortran consumer.f90)
target_link_libraries(subdirectory_consumer_fortran PRIVATE bgrid::fortran)
