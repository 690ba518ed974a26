# bgrid: a bounding-grid pair finder for SPH, with a C++ core, a C API, a Fortran module,
# drop-in replacements for the Liu & Liu neighbour searches, and the legacy SPH code they serve.
cmake_minimum_required(VERSION 3.25)
project(bgrid
  VERSION 0.1.0
  DESCRIPTION "Bounding-grid pair finder for SPH, with Fortran drop-ins for Liu & Liu codes"
  LANGUAGES NONE)

# The languages are enabled one by one, so that a missing compiler stops configuration with the
# Debian package to install rather than CMake's generic "No CMAKE_<LANG>_COMPILER could be found".
include(CheckLanguage)
foreach(lang_package "CXX|g++" "Fortran|gfortran")
  string(REPLACE "|" ";" lang_package "${lang_package}")
  list(GET lang_package 0 lang)
  list(GET lang_package 1 package)
  check_language(${lang})
  if(NOT CMAKE_${lang}_COMPILER)
    message(FATAL_ERROR
      "bgrid needs a ${lang} compiler, and none was found.\n"
      "On Debian or Ubuntu install it with:  apt-get install -y ${package}\n"
      "(tests/setup.sh installs every missing package.)")
  endif()
  enable_language(${lang})
endforeach()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BGRID_ENABLE_OPENMP "Parallelise the pair finder with OpenMP" ON)
# Tests and benchmarks are on by default only in bgrid's own build: a project that adds bgrid
# with add_subdirectory (or FetchContent) gets the libraries, and needs neither GoogleTest nor
# nanoflann nor gnuplot.
option(BGRID_BUILD_TESTS "Build the test suites and register them with CTest"
       ${PROJECT_IS_TOP_LEVEL})
option(BGRID_BUILD_BENCHMARKS "Build the benchmark executables" ${PROJECT_IS_TOP_LEVEL})
# bgrid_mpi, the pair finder over MPI ranks, is a separate library: serial users need no MPI.
# FindMPI looks for MPI's C interface through the C compiler, so C is enabled when there is one.
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
option(BGRID_ENABLE_MPI "Build bgrid_mpi, the pair finder over MPI ranks" ${MPI_C_FOUND})
option(BGRID_NATIVE "Compile for the build machine (-march=native); results do not depend on it" OFF)
set(BGRID_SANITIZE "" CACHE STRING
  "Sanitizers to build with, a list for -fsanitize= (e.g. address,undefined); empty: none")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Every Fortran module of the build lands in one include directory.
set(BGRID_FORTRAN_MODULE_DIR ${PROJECT_BINARY_DIR}/fortran_modules)
set(CMAKE_Fortran_MODULE_DIRECTORY ${BGRID_FORTRAN_MODULE_DIR})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cpp/cmake)
include(BgridDependencies)
include(BgridCompilerOptions)

include(GNUInstallDirs)

add_subdirectory(cpp)
add_subdirectory(cpp/mpi)
add_subdirectory(fortran)
add_subdirectory(legacy_sph)
include(BgridInstall)

if(BGRID_BUILD_TESTS)
  enable_testing()
endif()
if(BGRID_BUILD_TESTS OR BGRID_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
