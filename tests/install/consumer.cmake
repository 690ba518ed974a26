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
# book shock tube, in one folder, with a .f90, a .for and a .F source beside the .f ones; every
# program's output files must equal the golden files of the legacy direct_find, byte for byte.
# The programs built with the README's lines run from an empty environment (env -i
# PATH=/usr/bin:/bin), so they must find libbgrid.so in the temporary prefix by themselves.
#
#   cmake -DMODE=... -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -P consumer.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v MODE BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer.cmake needs -D${v}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
install_bgrid(${prefix})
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

# The Liu & Liu program in one folder: its sources (three of them as .f90, .for and .F) and the
# book shock tube's param.inc, once for the drop-in and once for its own-kernel variant.
set(program ${WORK}/sph)
set(own ${WORK}/sph_own_kernel)
legacy_sph_files(main routines includes)
foreach(dir ${program} ${own})
  copy_routines(${dir})
  file(COPY ${main} ${includes} ${SOURCE_DIR}/legacy_sph/scenes/shock_tube/param.inc
       DESTINATION ${dir})
endforeach()
set(example ${WORK}/neighbours)
file(MAKE_DIRECTORY ${example})
snippet(modern-fortran ${example}/neighbours.f90)
# The programs built with the README's lines must find libbgrid.so by themselves: nothing of the
# environment that ctest gives (LD_LIBRARY_PATH, ...) reaches them, at build or at run time.
unset(ENV{LD_LIBRARY_PATH})
set(fresh env -i PATH=/usr/bin:/bin)
# The runs to check, "<program>|<scene>|<steps>[|<environment>...]": each must write its scene's
# golden files. A program runs in ${fresh}, plus the variables its entry names.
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
    build_without_build_type(${dir} ${prefix})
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
  # legacy_sph's own plain Makefile builds its bgrid variants through pkg-config too. It links
  # without an rpath, so its programs run with LD_LIBRARY_PATH.
  file(COPY ${SOURCE_DIR}/legacy_sph DESTINATION ${WORK} PATTERN build EXCLUDE)
  run("make bgrid" DIR ${WORK}/legacy_sph COMMAND make -j2 bgrid)
  set(ld LD_LIBRARY_PATH=${prefix}/lib)
  list(APPEND runs "${WORK}/legacy_sph/build/bin/shock_tube_bgrid|shock_tube|40|${ld}"
                   "${WORK}/legacy_sph/build/bin/shear_cavity_bgrid|shear_cavity|500|${ld}")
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
  set(environment "")
  list(LENGTH entry n)
  if(n GREATER 3)
    list(SUBLIST entry 3 -1 environment)
  endif()
  math(EXPR k "${k} + 1")
  set(dir ${WORK}/run${k})
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/stdin.txt "${steps}\n0\n")
  run("the book ${scene} with ${p}" DIR ${dir} INPUT ${dir}/stdin.txt
      COMMAND ${fresh} ${environment} ${p})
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

run("the modern-Fortran example" DIR ${example} COMMAND ${fresh} ${neighbours})
if(NOT output MATCHES "^[0-9]+ pairs, [0-9.]+ per particle")
  message(FATAL_ERROR "unexpected output of the example: ${output}")
endif()
message(STATUS "${MODE}: installed, built and ran; the book runs' files are the golden ones; "
               "the example says: ${output}")
