# Installs the flang tree into a prefix of its own and checks what a flang user gets: the C
# library, bgrid.fi, the drop-in sources and the CMake package; bgrid.mod under
# include/bgrid/<compiler id>-<version>/ exactly when the flang tree built the module. A flang
# consumer (consumer/) then builds the shock tube with the installed drop-in through
# find_package(bgrid), and its book run must write the files of the flang direct_find run.
#   cmake -DSOURCE_DIR=... -DFLANG_TREE=... -DWORK=... -DFLANG=... -DGENERATOR=...
#         -DREFERENCE=<data dir> -DFILES=a,b -DRUN_CASE=... -P install_consumer.cmake
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run("install the flang tree" COMMAND ${CMAKE_COMMAND} --install ${FLANG_TREE} --prefix ${prefix})

file(GLOB compiler_file ${FLANG_TREE}/CMakeFiles/*/CMakeFortranCompiler.cmake)
include(${compiler_file})
set(mod_dir include/bgrid/${CMAKE_Fortran_COMPILER_ID}-${CMAKE_Fortran_COMPILER_VERSION})
file(STRINGS ${FLANG_TREE}/CMakeCache.txt module REGEX "^BGRID_FORTRAN_MODULE:INTERNAL=TRUE$")

set(expected include/bgrid/bgrid.h include/bgrid/bgrid.fi lib/cmake/bgrid/bgridConfig.cmake
    lib/pkgconfig/bgrid.pc share/bgrid/dropin/direct_find.f share/bgrid/dropin/link_list.f
    share/bgrid/dropin/bgrid_dropin.f share/bgrid/dropin/own_kernel/bgrid_own_kernel.f)
file(GLOB libs ${prefix}/lib*/libbgrid.a)
if(NOT libs)
  message(FATAL_ERROR "the install has no libbgrid.a")
endif()
get_filename_component(libdir ${libs} DIRECTORY)
file(RELATIVE_PATH libdir ${prefix} ${libdir})
list(TRANSFORM expected REPLACE "^lib/" "${libdir}/")
set(absent "")
if(module)
  list(APPEND expected ${mod_dir}/bgrid.mod ${mod_dir}/bgrid.fi ${libdir}/pkgconfig/bgrid-fortran.pc)
else()
  # No module: no .mod anywhere, no module library, no bgrid-fortran.pc.
  set(absent ${libdir}/libbgrid_fortran.a ${libdir}/libbgrid_fortran.so
      ${libdir}/pkgconfig/bgrid-fortran.pc)
  file(GLOB_RECURSE mods ${prefix}/*.mod)
  if(mods)
    message(FATAL_ERROR "the flang tree has no module bgrid, yet the install holds ${mods}")
  endif()
endif()
foreach(f IN LISTS expected)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
foreach(f IN LISTS absent)
  if(EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install holds ${f}, but the flang tree built no module bgrid")
  endif()
endforeach()

# The consumer, with the flang tree's linker flags (the flang runtime's folder).
file(STRINGS ${FLANG_TREE}/CMakeCache.txt link_flags REGEX "^CMAKE_EXE_LINKER_FLAGS:")
string(REGEX REPLACE "^[^=]*=" "" link_flags "${link_flags}")
file(STRINGS ${FLANG_TREE}/CMakeCache.txt cxx REGEX "^CMAKE_CXX_COMPILER:")
string(REGEX REPLACE "^[^=]*=" "" cxx "${cxx}")
set(consumer ${WORK}/consumer)
run("configure the flang consumer" COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/consumer
    -B ${consumer} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_Fortran_COMPILER=${FLANG}
    -DCMAKE_CXX_COMPILER=${cxx} "-DCMAKE_EXE_LINKER_FLAGS=${link_flags}"
    -DCMAKE_PREFIX_PATH=${prefix} -DLEGACY_SPH_DIR=${SOURCE_DIR}/legacy_sph
    -DPARAM_INC_DIR=${FLANG_TREE}/legacy_sph/legacy_sph_include/shock_tube_bgrid)
file(GLOB consumer_compiler ${consumer}/CMakeFiles/*/CMakeFortranCompiler.cmake)
include(${consumer_compiler})
if(NOT CMAKE_Fortran_COMPILER_ID STREQUAL "LLVMFlang")
  message(FATAL_ERROR "the consumer's Fortran compiler is ${CMAKE_Fortran_COMPILER_ID}")
endif()
string(REGEX MATCH "bgrid: [^\n]*" note "${output}")
if(note)
  message(STATUS "find_package says: ${note}")
endif()
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
run("build the flang consumer" COMMAND ${CMAKE_COMMAND} --build ${consumer} --parallel ${cores})

# Its book run, through the runner of tests/legacy.
string(REPLACE "," ";" files "${FILES}")
set(case ${WORK}/run.cmake)
file(WRITE ${case} "set(PROGRAM ${consumer}/shock_tube)\nset(WORKDIR ${WORK}/run)\n"
  "set(INPUT 40 0)\nset(EXPECT_REGEX \"search: direct_find\")\nset(FILES ${files})\n"
  "set(SAME_AS ${REFERENCE})\n")
run("the consumer's book run" COMMAND ${CMAKE_COMMAND} -DCASE=${case} -P ${RUN_CASE})
list(LENGTH files n)
message(STATUS "installed into ${prefix}; the flang consumer's ${n} files equal the flang "
               "direct_find run's")
