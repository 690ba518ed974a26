# Installs the build tree into a temporary prefix and builds programs outside the project against
# the installed tree, with the snippets of README.md as a user copies them:
#
#   MODE=cmake     the Liu & Liu program with the README's CMakeLists.txt (bgrid::dropin), and
#                  the modern-Fortran example with find_package(bgrid) and bgrid::fortran
#   MODE=makefile  the Liu & Liu program with the README's makefile (pkg-config bgrid), and the
#                  modern-Fortran example with gfortran and pkg-config bgrid-fortran
#
# The Liu & Liu program is legacy_sph with its direct_find.f and link_list.f, built for the book
# shock tube; its output files must equal the golden files of its own direct_find, byte for byte.
#
#   cmake -DMODE=... -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -P consumer.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v MODE BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer.cmake needs -D${v}=...")
  endif()
endforeach()

function(run what)
  cmake_parse_arguments(PARSE_ARGV 1 a "" "DIR;INPUT" "COMMAND")
  set(extra "")
  if(a_INPUT)
    list(APPEND extra INPUT_FILE ${a_INPUT})
  endif()
  execute_process(COMMAND ${a_COMMAND} WORKING_DIRECTORY ${a_DIR} RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE out ${extra})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${a_COMMAND}\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

# snippet(<name> <file>): writes the code block that follows "<!-- snippet: name -->" in README.md.
function(snippet name file)
  file(READ ${SOURCE_DIR}/README.md text)
  string(FIND "${text}" "<!-- snippet: ${name} -->\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md has no snippet '${name}'")
  endif()
  string(SUBSTRING "${text}" ${at} -1 text)
  string(FIND "${text}" "\n```" open)
  math(EXPR open "${open} + 4")
  string(SUBSTRING "${text}" ${open} -1 text)
  string(FIND "${text}" "\n" eol)            # the rest of the fence line (the language)
  math(EXPR eol "${eol} + 1")
  string(SUBSTRING "${text}" ${eol} -1 text)
  string(FIND "${text}" "\n```" close)
  if(close EQUAL -1)
    message(FATAL_ERROR "README.md: snippet '${name}' is not closed")
  endif()
  math(EXPR close "${close} + 1")
  string(SUBSTRING "${text}" 0 ${close} text)
  file(WRITE ${file} "${text}")
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" DIR ${BUILD_DIR} COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/bgrid/bgrid.h include/bgrid/bgrid.fi share/bgrid/dropin/direct_find.f
          share/bgrid/dropin/own_kernel/link_list.f lib/pkgconfig/bgrid.pc lib/cmake/bgrid/bgridConfig.cmake
          lib/cmake/bgrid/bgridConfigVersion.cmake lib/libbgrid.a lib/libbgrid.so lib/libbgrid_fortran.a
          lib/libbgrid_fortran.so)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
file(GLOB_RECURSE mods ${prefix}/include/bgrid/*/bgrid.mod)
if(NOT mods)
  message(FATAL_ERROR "the install lacks include/bgrid/<compiler>-<version>/bgrid.mod")
endif()

# The Liu & Liu program: its sources and the book shock tube's param.inc.
set(program ${WORK}/sph)
file(GLOB sources ${SOURCE_DIR}/legacy_sph/src/*.f ${SOURCE_DIR}/legacy_sph/src/*.inc)
file(COPY ${sources} ${SOURCE_DIR}/legacy_sph/scenes/shock_tube/param.inc DESTINATION ${program})
set(example ${WORK}/neighbours)
file(MAKE_DIRECTORY ${example})
snippet(modern-fortran ${example}/neighbours.f90)
set(ENV{LD_LIBRARY_PATH} ${prefix}/lib)
set(extra_programs "")

if(MODE STREQUAL cmake)
  snippet(dropin-cmake ${program}/CMakeLists.txt)
  run("configure the program" DIR ${program} COMMAND ${CMAKE_COMMAND} -S . -B build
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
  run("build the program" DIR ${program} COMMAND ${CMAKE_COMMAND} --build build)
  set(sph ${program}/build/sph)
  file(WRITE ${example}/CMakeLists.txt
    "cmake_minimum_required(VERSION 3.16)\nproject(neighbours LANGUAGES Fortran)\n"
    "find_package(bgrid 0.1 REQUIRED)\nadd_executable(neighbours neighbours.f90)\n"
    "target_link_libraries(neighbours PRIVATE bgrid::fortran)\n")
  run("configure the example" DIR ${example} COMMAND ${CMAKE_COMMAND} -S . -B build
      -DCMAKE_PREFIX_PATH=${prefix})
  run("build the example" DIR ${example} COMMAND ${CMAKE_COMMAND} --build build)
  set(neighbours ${example}/build/neighbours)
elseif(MODE STREQUAL makefile)
  # As the README says: the program's own direct_find.f and link_list.f are moved away.
  file(REMOVE ${program}/direct_find.f ${program}/link_list.f)
  snippet(dropin-makefile ${program}/Makefile)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  run("pkg-config" DIR ${program} COMMAND pkg-config --libs bgrid)
  if(NOT output MATCHES "-lstdc\\+\\+")
    message(FATAL_ERROR "pkg-config --libs bgrid lacks -lstdc++: ${output}")
  endif()
  run("make the program" DIR ${program} COMMAND make)
  set(sph ${program}/sph)
  # legacy_sph's own plain Makefile builds its bgrid variant through pkg-config too.
  file(COPY ${SOURCE_DIR}/legacy_sph/src ${SOURCE_DIR}/legacy_sph/scenes
            ${SOURCE_DIR}/legacy_sph/Makefile DESTINATION ${WORK}/legacy_sph)
  run("make shock_tube_bgrid" DIR ${WORK}/legacy_sph COMMAND make shock_tube_bgrid)
  list(APPEND extra_programs ${WORK}/legacy_sph/build/bin/shock_tube_bgrid)
  run("pkg-config" DIR ${example} COMMAND pkg-config --cflags --libs bgrid-fortran)
  string(STRIP "${output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run("compile the example" DIR ${example} COMMAND gfortran neighbours.f90 ${flags} -o neighbours)
  set(neighbours ${example}/neighbours)
else()
  message(FATAL_ERROR "MODE must be cmake or makefile")
endif()

# The book shock tube: the same files as the program's own direct_find wrote (the golden files).
set(k 0)
foreach(p IN LISTS sph extra_programs)
  math(EXPR k "${k} + 1")
  set(dir ${WORK}/run${k})
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/stdin.txt "40\n0\n")
  run("the book shock tube with ${p}" DIR ${dir} COMMAND ${p} INPUT ${dir}/stdin.txt)
  foreach(f ini_xv.dat ini_state.dat ini_other.dat f_xv.dat f_state.dat f_other.dat)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${dir}/data/${f}
                            ${SOURCE_DIR}/tests/legacy/golden/shock_tube/${f} RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${f} of ${p} differs from the legacy direct_find's")
    endif()
  endforeach()
endforeach()

run("the modern-Fortran example" DIR ${example} COMMAND ${neighbours})
if(NOT output MATCHES "^[0-9]+ pairs, [0-9.]+ per particle")
  message(FATAL_ERROR "unexpected output of the example: ${output}")
endif()
message(STATUS "${MODE}: installed, built and ran; the shock tube's files are the golden ones; "
               "the example says: ${output}")
