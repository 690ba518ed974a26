# Installs the build tree into a temporary prefix and builds programs outside the project against
# the installed tree, with the snippets of README.md as a user copies them:
#
#   MODE=cmake     the Liu & Liu program with the README's CMakeLists.txt (bgrid::dropin) and its
#                  own-kernel variant, and the modern-Fortran example with the README's
#                  CMakeLists.txt (find_package(bgrid), bgrid::fortran)
#   MODE=makefile  the Liu & Liu program with the README's makefile (pkg-config bgrid) and its
#                  own-kernel lines, legacy_sph's own Makefile (make bgrid: both scenes), and the
#                  modern-Fortran example with the README's gfortran line (pkg-config bgrid-fortran)
#
# The Liu & Liu program is legacy_sph without its direct_find.f and link_list.f, built for the
# book shock tube; every program's output files must equal the golden files of the legacy
# direct_find, byte for byte.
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
foreach(mod IN LISTS mods)
  get_filename_component(mod_dir ${mod} DIRECTORY)
  if(NOT EXISTS ${mod_dir}/bgrid.fi)
    message(FATAL_ERROR "the install lacks bgrid.fi beside ${mod}")
  endif()
endforeach()

# The Liu & Liu program: its sources and the book shock tube's param.inc, once for the drop-in
# and once for its own-kernel variant.
set(program ${WORK}/sph)
set(own ${WORK}/sph_own_kernel)
file(GLOB sources ${SOURCE_DIR}/legacy_sph/src/*.f ${SOURCE_DIR}/legacy_sph/src/*.inc)
foreach(dir ${program} ${own})
  file(COPY ${sources} ${SOURCE_DIR}/legacy_sph/scenes/shock_tube/param.inc DESTINATION ${dir})
endforeach()
set(example ${WORK}/neighbours)
file(MAKE_DIRECTORY ${example})
snippet(modern-fortran ${example}/neighbours.f90)
set(ENV{LD_LIBRARY_PATH} ${prefix}/lib)
# The runs to check, "<program>|<scene>|<steps>": each must write its scene's golden files.
set(runs "")

if(MODE STREQUAL cmake)
  snippet(dropin-cmake ${program}/CMakeLists.txt)
  # The own-kernel variant, as the README says: bgrid_DROPIN_OWN_KERNEL_SOURCES in place of
  # bgrid_DROPIN_SOURCES.
  file(READ ${program}/CMakeLists.txt text)
  string(REPLACE "\${bgrid_DROPIN_SOURCES}" "\${bgrid_DROPIN_OWN_KERNEL_SOURCES}" own_text "${text}")
  if(own_text STREQUAL text)
    message(FATAL_ERROR "the README's CMakeLists.txt does not name \${bgrid_DROPIN_SOURCES}")
  endif()
  file(WRITE ${own}/CMakeLists.txt "${own_text}")
  foreach(dir ${program} ${own})
    run("configure ${dir}" DIR ${dir} COMMAND ${CMAKE_COMMAND} -S . -B build
        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
    run("build ${dir}" DIR ${dir} COMMAND ${CMAKE_COMMAND} --build build)
    list(APPEND runs "${dir}/build/sph|shock_tube|40")
  endforeach()
  snippet(modern-fortran-cmake ${example}/CMakeLists.txt)
  run("configure the example" DIR ${example} COMMAND ${CMAKE_COMMAND} -S . -B build
      -DCMAKE_PREFIX_PATH=${prefix})
  run("build the example" DIR ${example} COMMAND ${CMAKE_COMMAND} --build build)
  set(neighbours ${example}/build/neighbours)
elseif(MODE STREQUAL makefile)
  # As the README says: the program's own direct_find.f and link_list.f are moved away.
  file(REMOVE ${program}/direct_find.f ${program}/link_list.f ${own}/direct_find.f
              ${own}/link_list.f)
  snippet(dropin-makefile ${program}/Makefile)
  # The own-kernel makefile: the README's two lines in place of the vpath and OBJECTS lines.
  snippet(dropin-makefile-own-kernel ${WORK}/own_kernel_lines.mk)
  file(READ ${program}/Makefile text)
  file(STRINGS ${WORK}/own_kernel_lines.mk own_lines)
  foreach(line IN LISTS own_lines)
    string(REGEX MATCH "^[A-Za-z_]+" word "${line}")
    string(REGEX REPLACE "\n${word}[^\n]*" "\n${line}" replaced "${text}")
    if(replaced STREQUAL text)
      message(FATAL_ERROR "the README's makefile has no line '${word} ...' to replace")
    endif()
    set(text "${replaced}")
  endforeach()
  file(WRITE ${own}/Makefile "${text}")
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  run("pkg-config" DIR ${program} COMMAND pkg-config --libs bgrid)
  if(NOT output MATCHES "-lstdc\\+\\+")
    message(FATAL_ERROR "pkg-config --libs bgrid lacks -lstdc++: ${output}")
  endif()
  foreach(dir ${program} ${own})
    run("make ${dir}" DIR ${dir} COMMAND make)
    list(APPEND runs "${dir}/sph|shock_tube|40")
  endforeach()
  # legacy_sph's own plain Makefile builds its bgrid variants through pkg-config too.
  file(COPY ${SOURCE_DIR}/legacy_sph/src ${SOURCE_DIR}/legacy_sph/scenes
            ${SOURCE_DIR}/legacy_sph/Makefile DESTINATION ${WORK}/legacy_sph)
  run("make bgrid" DIR ${WORK}/legacy_sph COMMAND make -j2 bgrid)
  list(APPEND runs "${WORK}/legacy_sph/build/bin/shock_tube_bgrid|shock_tube|40"
                   "${WORK}/legacy_sph/build/bin/shear_cavity_bgrid|shear_cavity|500")
  snippet(modern-fortran-pkg-config ${example}/build.sh)
  run("build the example" DIR ${example} COMMAND sh ${example}/build.sh)
  set(neighbours ${example}/neighbours)
else()
  message(FATAL_ERROR "MODE must be cmake or makefile")
endif()

# The book runs: the same files as the program's own direct_find wrote (the golden files).
set(k 0)
foreach(entry IN LISTS runs)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 p)
  list(GET entry 1 scene)
  list(GET entry 2 steps)
  math(EXPR k "${k} + 1")
  set(dir ${WORK}/run${k})
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/stdin.txt "${steps}\n0\n")
  run("the book ${scene} with ${p}" DIR ${dir} COMMAND ${p} INPUT ${dir}/stdin.txt)
  file(GLOB golden RELATIVE ${SOURCE_DIR}/tests/legacy/golden/${scene}
       ${SOURCE_DIR}/tests/legacy/golden/${scene}/*.dat)
  foreach(f IN LISTS golden)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${dir}/data/${f}
                            ${SOURCE_DIR}/tests/legacy/golden/${scene}/${f} RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${f} of ${p} differs from the legacy direct_find's")
    endif()
  endforeach()
  list(LENGTH golden nfiles)
  message(STATUS "${scene}, ${steps} steps, ${p}: ${nfiles} files the same as the golden ones")
endforeach()

run("the modern-Fortran example" DIR ${example} COMMAND ${neighbours})
if(NOT output MATCHES "^[0-9]+ pairs, [0-9.]+ per particle")
  message(FATAL_ERROR "unexpected output of the example: ${output}")
endif()
message(STATUS "${MODE}: installed, built and ran; the book runs' files are the golden ones; "
               "the example says: ${output}")
