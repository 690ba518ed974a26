# A C program on an installed bgrid, through find_package(bgrid) and bgrid::mpi.
cmake_minimum_required(VERSION 3.25)
project(bgrid_mpi_consumer LANGUAGES C)
find_package(bgrid REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE bgrid::mpi)
