# The README's swap-in on the layout of a real Liu & Liu program, which is not one flat folder:
#
#   app/sph.f          the main program, which includes '../src/param.inc' (and its other .inc
#                      files the same way)
#   src/*.f            the routines, with the program's own direct_find.f and link_list.f
#   src/*.inc          param.inc (the book shock tube's) and the other include files
#   src/time_print.f90 a free-form routine (this folder's time_print.f90), and one routine each
#   src/time_elapsed.for   as .for and as .F, the other extensions of Fortran sources
#   src/eos.F
#
# Generated from legacy_sph's sources, it is built twice from an install of bgrid in a temporary
# prefix: with the README's snippet for several folders (MODE=makefile: dropin-makefile-folders;
# MODE=cmake: dropin-cmake-folders, configured without a build type), and as the reference, with
# its own direct_find.f and link_list.f and the same compiler flags. Both are run from an empty
# environment (env -i PATH=/usr/bin:/bin: no LD_LIBRARY_PATH), so the drop-in program must find
# libbgrid.so by itself, and must write the same output files as the reference, byte for byte
# (and as the golden files of the legacy direct_find).
#
#   cmake -DMODE=... -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... [-DLEGACY_MAIN=sph.f
#         -DLEGACY_SOURCES=a.f,b.f,...] -P real_layout.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v MODE BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "real_layout.cmake needs -D${v}=...")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
install_bgrid(${prefix})

# The layout, in <dir>/app and <dir>/src.
legacy_sph_files(main routines includes)
function(make_layout dir)
  file(MAKE_DIRECTORY ${dir}/app ${dir}/src)
  file(READ ${main} text)
  string(REGEX REPLACE "(\n +[Ii][Nn][Cc][Ll][Uu][Dd][Ee] +')([^'/]+')" "\\1../src/\\2" moved
         "${text}")
  if(NOT moved MATCHES "\n +[Ii][Nn][Cc][Ll][Uu][Dd][Ee] +'\\.\\./src/param\\.inc'")
    message(FATAL_ERROR "${main} does not include 'param.inc' in a line of its own")
  endif()
  get_filename_component(name ${main} NAME)
  file(WRITE ${dir}/app/${name} "${moved}")
  file(COPY ${includes} ${SOURCE_DIR}/legacy_sph/scenes/shock_tube/param.inc
       DESTINATION ${dir}/src)
  copy_routines(${dir}/src)
  foreach(f direct_find.f link_list.f)
    if(NOT EXISTS ${dir}/src/${f})
      message(FATAL_ERROR "legacy_sph has no ${f}: the reference needs the program's own")
    endif()
  endforeach()
endfunction()
set(program ${WORK}/program)
set(reference ${WORK}/reference)
make_layout(${program})
make_layout(${reference})

# Builds happen in an environment without LD_LIBRARY_PATH too, so that nothing the build tree of
# bgrid set can help the programs find the library.
unset(ENV{LD_LIBRARY_PATH})
if(MODE STREQUAL makefile)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  snippet(dropin-makefile-folders ${program}/Makefile)
  # The reference: every source of the layout, its own direct_find.f and link_list.f included,
  # compiled by the snippet's own FC and FFLAGS lines.
  file(STRINGS ${program}/Makefile flags REGEX "^(FC|FFLAGS) *:?=")
  list(LENGTH flags n)
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "the README's makefile for several folders has no FC and FFLAGS lines")
  endif()
  list(JOIN flags "\n" flags)
  set(tab "\t")
  file(WRITE ${reference}/Makefile "${flags}
SOURCES := $(wildcard app/*.f src/*.f src/*.for src/*.F src/*.f90)
OBJECTS := $(addsuffix .o,$(basename $(SOURCES)))
sph: $(OBJECTS)
${tab}$(FC) -o $@ $^
%.o: %.f
${tab}$(FC) $(FFLAGS) -c $< -o $@
%.o: %.for
${tab}$(FC) $(FFLAGS) -c $< -o $@
%.o: %.F
${tab}$(FC) $(FFLAGS) -c $< -o $@
%.o: %.f90
${tab}$(FC) $(FFLAGS) -c $< -o $@
")
  foreach(dir ${program} ${reference})
    run("make in ${dir}" DIR ${dir} COMMAND make)
  endforeach()
  set(exe ${program}/sph)
  set(reference_exe ${reference}/sph)
elseif(MODE STREQUAL cmake)
  snippet(dropin-cmake-folders ${program}/CMakeLists.txt)
  # The reference: the snippet without what bgrid adds (the package, its drop-in sources, the
  # filter of the program's own files, the link), so the same build type and compile options.
  file(READ ${program}/CMakeLists.txt text)
  set(cut "\n[^\n]*find_package\\(bgrid[^\n]*" " *\\\${bgrid_DROPIN_SOURCES}"
          "\nlist\\(FILTER sources[^\n]*" "\ntarget_link_libraries\\([^\n]*bgrid::dropin[^\n]*")
  foreach(pattern IN LISTS cut)
    string(REGEX REPLACE "${pattern}" "" shorter "${text}")
    if(shorter STREQUAL text)
      message(FATAL_ERROR "the README's CMakeLists.txt for several folders has no '${pattern}'")
    endif()
    set(text "${shorter}")
  endforeach()
  string(REGEX REPLACE "#[^\n]*" "" code "${text}")
  if(code MATCHES "bgrid")
    message(FATAL_ERROR "the reference CMakeLists.txt still uses bgrid:\n${text}")
  endif()
  file(WRITE ${reference}/CMakeLists.txt "${text}")
  foreach(dir ${program} ${reference})
    build_without_build_type(${dir} ${prefix})
  endforeach()
  set(exe ${program}/build/sph)
  set(reference_exe ${reference}/build/sph)
else()
  message(FATAL_ERROR "MODE must be makefile or cmake")
endif()

# The drop-in program holds the drop-in and gets bgrid from the shared libbgrid.so (which the run
# below must find by itself) or from the static library; the reference holds no bgrid at all.
find_program(NM nm REQUIRED)
find_program(READELF readelf REQUIRED)
run("nm" DIR ${WORK} COMMAND ${NM} ${exe})
if(NOT output MATCHES "[Tt] bgrid_dropin_find_\n")
  message(FATAL_ERROR "${exe} does not hold the drop-in (bgrid_dropin_find_)")
endif()
set(static_bgrid FALSE)
if(output MATCHES "[Tt] bgrid_create\n")
  set(static_bgrid TRUE)
endif()
run("readelf" DIR ${WORK} COMMAND ${READELF} -d ${exe})
if(output MATCHES "NEEDED[^\n]*libbgrid\\.so")
  set(linked "the shared libbgrid.so")
elseif(static_bgrid)
  set(linked "the static libbgrid.a")
else()
  message(FATAL_ERROR "${exe} neither needs libbgrid.so nor holds bgrid_create")
endif()
run("nm" DIR ${WORK} COMMAND ${NM} ${reference_exe})
if(output MATCHES "bgrid")
  message(FATAL_ERROR "the reference ${reference_exe} holds bgrid's code")
endif()

# The book shock tube, 40 steps, from an empty environment.
foreach(kind program reference)
  set(dir ${WORK}/run_${kind})
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/stdin.txt "40\n0\n")
  if(kind STREQUAL program)
    set(p ${exe})
  else()
    set(p ${reference_exe})
  endif()
  run("${p}, run from env -i PATH=/usr/bin:/bin" DIR ${dir} INPUT ${dir}/stdin.txt
      COMMAND env -i PATH=/usr/bin:/bin ${p})
endforeach()
same_files("${MODE}: the drop-in program's output" ${WORK}/run_program/data
           ${WORK}/run_reference/data)
set(golden ${SOURCE_DIR}/tests/legacy/golden/shock_tube)
file(GLOB golden_files RELATIVE ${golden} ${golden}/*.dat)
foreach(f IN LISTS golden_files)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/run_program/data/${f}
                          ${golden}/${f} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${f} of ${exe} differs from the golden file of the legacy direct_find")
  endif()
endforeach()
list(LENGTH routines nroutines)
list(LENGTH golden_files ngolden)
message(STATUS "${MODE}: app/ + src/ (${nroutines} routines, .f .f90 .for .F) built with the "
               "README's snippet against ${prefix}, linked to ${linked}, run from env -i: "
               "${nfiles} output files "
               "byte-identical to the reference's (own direct_find.f, same flags), ${ngolden} "
               "to the golden files")
