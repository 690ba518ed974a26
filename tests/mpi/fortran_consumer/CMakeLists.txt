# A Fortran program on an installed bgrid, through find_package(bgrid) and bgrid::fortran_mpi;
# MPI's Fortran module comes from the program's own find_package(MPI).
cmake_minimum_required(VERSION 3.25)
project(bgrid_fortran_mpi_consumer LANGUAGES Fortran)
find_package(bgrid REQUIRED)
find_package(MPI REQUIRED COMPONENTS Fortran)
add_executable(consumer consumer.f90)
target_link_libraries(consumer PRIVATE bgrid::fortran_mpi MPI::MPI_Fortran)
