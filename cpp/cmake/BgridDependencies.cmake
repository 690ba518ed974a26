# Finds bgrid's dependencies. Each comes from a Debian package; when one is missing, configuration
# stops with a message that names the package to install.

macro(bgrid_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR
      "bgrid needs ${what}, which was not found.\n"
      "On Debian or Ubuntu install it with:  apt-get install -y ${package}\n"
      "(tests/setup.sh installs every missing package.)")
  endif()
endmacro()

if(NOT CMAKE_Fortran_COMPILER_ID MATCHES "^(GNU|LLVMFlang)$")
  message(WARNING "bgrid is tested with gfortran (Debian package gfortran) and flang-new 16 "
                  "(flang-16); ${CMAKE_Fortran_COMPILER_ID} is untested.")
endif()

find_package(Eigen3 3.3 QUIET NO_MODULE)
bgrid_require(Eigen3_FOUND "Eigen 3 (Eigen3Config.cmake)" libeigen3-dev)

if(BGRID_ENABLE_OPENMP)
  find_package(OpenMP QUIET COMPONENTS CXX)
  bgrid_require(OpenMP_CXX_FOUND "OpenMP for C++ (shipped with g++)" "g++")
endif()

if(BGRID_BUILD_TESTS)
  find_package(GTest QUIET CONFIG)
  if(NOT GTest_FOUND)
    find_package(GTest QUIET MODULE)
  endif()
  bgrid_require(GTest_FOUND "GoogleTest" "googletest libgtest-dev")
endif()
