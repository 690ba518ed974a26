# legacy_sph: a Liu & Liu style SPH code in fixed-form Fortran 77, with its scenes.
#
# Every program is the same set of sources compiled against one scene's param.inc. The functions
# below build such a program (or the same sources minus the main program, as a library for test
# programs), with PARAMETER values changed by name and source files swapped for others:
#
#   legacy_sph_add_program(<name> SCENE <scene> [NNPS <1|2>] [PARAMS "<name>=<value>" ...]
#                          [REPLACE <file.f> <other.f> ...] [SOURCES <file.f> ...]
#                          [LINK <target> ...])
#   legacy_sph_add_library(<name> SCENE <scene> ...same options...)
#
# SCENE names a folder of legacy_sph/scenes/: a book scene with its param.inc, or an overlay of one
# (overlay.txt, see _legacy_sph_scene). PARAMS sets PARAMETER values of the scene's param.inc, after
# the overlay's (NNPS n is short for PARAMS nnps=n). REPLACE swaps a file of legacy_sph/src/ or
# legacy_sph/harness/ (by file name) for another file (a path relative to the calling
# CMakeLists.txt, or absolute). SOURCES adds files (paths as for REPLACE). LINK adds libraries, for
# example the bgrid drop-in's. The library carries the generated param.inc and the include files
# of legacy_sph/src/ and legacy_sph/harness/ as PUBLIC include directories, so a test program that
# links it compiles against the same param.inc.

set(LEGACY_SPH_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "legacy_sph source folder")

# The sources come from sources.txt, the list the Makefile reads too: the book's routines of src/
# and our harness of harness/, as paths relative to this folder. The main program is src/sph.f.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sources.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sources.txt _legacy_sph_lines REGEX "^[a-z]")
set(_legacy_sph_sources "")
foreach(line IN LISTS _legacy_sph_lines)
  string(STRIP "${line}" line)
  if(NOT line STREQUAL "src/sph.f")
    list(APPEND _legacy_sph_sources ${line})
  endif()
endforeach()
set(LEGACY_SPH_MAIN src/sph.f CACHE INTERNAL "legacy_sph main program")
set(LEGACY_SPH_SOURCES ${_legacy_sph_sources}
  CACHE INTERNAL "legacy_sph sources without the main program")
set(LEGACY_SPH_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/harness
  CACHE INTERNAL "legacy_sph folders of include files besides param.inc")

# _legacy_sph_scene(<name> <scene> <base_var> <text_var> <params_var>): the scene's base (a book
# scene, the folder that holds a param.inc), the text that starts <name>'s param.inc, and the
# PARAMS of the scene. A book scene (shock_tube, shear_cavity) is its param.inc with no PARAMS.
# Every other scene is an overlay: its folder holds overlay.txt, whose line "base=<scene>" names
# a book scene and whose other lines "<name>=<value>" are the PARAMETERs it changes; lines that
# start with '#' describe the scene and head the generated param.inc as '!' comments.
function(_legacy_sph_scene name scene base_var text_var params_var)
  set(dir ${LEGACY_SPH_DIR}/scenes/${scene})
  set(params "")
  set(head "")
  if(EXISTS ${dir}/param.inc)
    set(base ${scene})
  elseif(EXISTS ${dir}/overlay.txt)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/overlay.txt)
    file(STRINGS ${dir}/overlay.txt lines)
    set(base "")
    set(changes "")
    foreach(line IN LISTS lines)
      if(line MATCHES "^#(.*)$")
        string(APPEND head "!${CMAKE_MATCH_1}\n")
      elseif(line MATCHES "^base=([a-z_0-9]+)$")
        set(base ${CMAKE_MATCH_1})
      elseif(line MATCHES "^([a-z_0-9]+)=(.+)$")
        list(APPEND params "${line}")
        string(APPEND changes "!   ${CMAKE_MATCH_1} = ${CMAKE_MATCH_2}\n")
      elseif(NOT line STREQUAL "")
        message(FATAL_ERROR "legacy_sph: ${name}: scenes/${scene}/overlay.txt: '${line}' is "
                            "none of '# comment', 'base=<scene>', '<name>=<value>'")
      endif()
    endforeach()
    if(NOT base OR NOT EXISTS ${LEGACY_SPH_DIR}/scenes/${base}/param.inc)
      message(FATAL_ERROR "legacy_sph: ${name}: scenes/${scene}/overlay.txt names no book scene "
                          "(base=${base})")
    endif()
    string(PREPEND head "! Scene ${scene} (scenes/${scene}/overlay.txt): scenes/${base}/param.inc"
                        " with\n${changes}")
    string(APPEND head "!\n")
  else()
    message(FATAL_ERROR "legacy_sph: ${name}: no scene '${scene}' (no param.inc or overlay.txt "
                        "in ${dir})")
  endif()
  set(inc ${LEGACY_SPH_DIR}/scenes/${base}/param.inc)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${inc})
  file(READ ${inc} text)
  set(${base_var} ${base} PARENT_SCOPE)
  set(${text_var} "${head}${text}" PARENT_SCOPE)
  set(${params_var} "${params}" PARENT_SCOPE)
endfunction()

# _legacy_sph_prepare(<name> <with_main> <args>...): writes <name>'s param.inc and sets
# <name>_sources, <name>_include and <name>_link in the caller's scope.
function(_legacy_sph_prepare name with_main)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "SCENE;NNPS" "PARAMS;REPLACE;SOURCES;LINK")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "legacy_sph: ${name}: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SCENE)
    message(FATAL_ERROR "legacy_sph: ${name}: no SCENE")
  endif()
  _legacy_sph_scene(${name} ${arg_SCENE} base_scene text params)

  # param.inc with the PARAMETER values replaced by name, the overlay's first and then the
  # caller's. Each name has exactly one statement "parameter (name = value)" in a book scene's
  # param.inc.
  list(APPEND params ${arg_PARAMS})
  if(arg_NNPS)
    list(APPEND params "nnps=${arg_NNPS}")
  endif()
  foreach(p IN LISTS params)
    if(NOT p MATCHES "^([a-z_0-9]+)=(.+)$")
      message(FATAL_ERROR "legacy_sph: ${name}: PARAMS entry '${p}' is not <name>=<value>")
    endif()
    set(pname ${CMAKE_MATCH_1})
    set(pvalue ${CMAKE_MATCH_2})
    set(pattern "parameter \\(${pname} = [^)\n]*\\)")
    if(NOT text MATCHES "${pattern}")
      message(FATAL_ERROR "legacy_sph: ${name}: ${base_scene}/param.inc has no PARAMETER ${pname}")
    endif()
    string(REGEX REPLACE "${pattern}" "parameter (${pname} = ${pvalue})" text "${text}")
  endforeach()
  set(include_dir ${CMAKE_CURRENT_BINARY_DIR}/legacy_sph_include/${name})
  set(inc ${include_dir}/param.inc)
  set(old "")
  if(EXISTS ${inc})
    file(READ ${inc} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${inc} "${text}")
  endif()

  # Sources, with the named files swapped.
  set(names ${LEGACY_SPH_SOURCES})
  if(with_main)
    list(APPEND names ${LEGACY_SPH_MAIN})
  endif()
  set(sources "")
  set(basenames "")
  foreach(f IN LISTS names)
    list(APPEND sources ${LEGACY_SPH_DIR}/${f})
    get_filename_component(b ${f} NAME)
    list(APPEND basenames ${b})
  endforeach()
  list(LENGTH arg_REPLACE n)
  math(EXPR odd "${n} % 2")
  if(odd)
    message(FATAL_ERROR "legacy_sph: ${name}: REPLACE takes pairs <file.f> <other.f>")
  endif()
  while(arg_REPLACE)
    list(POP_FRONT arg_REPLACE old_file new_file)
    list(FIND basenames ${old_file} at)
    if(at EQUAL -1)
      message(FATAL_ERROR
        "legacy_sph: ${name}: REPLACE ${old_file}: not a file of legacy_sph/src or harness")
    endif()
    list(GET names ${at} old_path)
    get_filename_component(new_file ${new_file} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(REMOVE_ITEM sources ${LEGACY_SPH_DIR}/${old_path})
    list(APPEND sources ${new_file})
  endwhile()
  foreach(f IN LISTS arg_SOURCES)
    get_filename_component(f ${f} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${f})
  endforeach()

  set(${name}_sources ${sources} PARENT_SCOPE)
  set(${name}_include ${include_dir} ${LEGACY_SPH_INCLUDE} PARENT_SCOPE)
  set(${name}_link ${arg_LINK} PARENT_SCOPE)
endfunction()

# Options of every legacy_sph target: -O2 (outside Debug builds) and no FMA contraction
# (bgrid_exact_fp), so that results are reproducible bit for bit, and -Wall (bgrid_warnings).
# The spec's argument lists carry arguments that some routines do not use (w in art_visc, s and
# e in time_integration, ...); they stay for interface compatibility, so that warning alone is off
# (gfortran's; flang-new takes no -W option but -Werror).
function(_legacy_sph_options target scope)
  target_compile_options(${target} ${scope}
    $<$<AND:$<COMPILE_LANGUAGE:Fortran>,$<NOT:$<CONFIG:Debug>>>:-O2>
    $<$<AND:$<COMPILE_LANGUAGE:Fortran>,$<Fortran_COMPILER_ID:GNU>>:-Wno-unused-dummy-argument>)
  target_link_libraries(${target} ${scope} bgrid_exact_fp bgrid_warnings)
endfunction()

function(legacy_sph_add_program name)
  _legacy_sph_prepare(${name} TRUE ${ARGN})
  add_executable(${name} ${${name}_sources})
  target_include_directories(${name} PRIVATE ${${name}_include})
  _legacy_sph_options(${name} PRIVATE)
  if(${name}_link)
    target_link_libraries(${name} PRIVATE ${${name}_link})
  endif()
endfunction()

function(legacy_sph_add_library name)
  _legacy_sph_prepare(${name} FALSE ${ARGN})
  add_library(${name} STATIC ${${name}_sources})
  target_include_directories(${name} PUBLIC ${${name}_include})
  _legacy_sph_options(${name} PRIVATE)
  if(${name}_link)
    target_link_libraries(${name} PUBLIC ${${name}_link})
  endif()
endfunction()

# The four programs: each scene with the code's own searches.
legacy_sph_add_program(shock_tube_direct SCENE shock_tube NNPS 1)
legacy_sph_add_program(shear_cavity_direct SCENE shear_cavity NNPS 1)
legacy_sph_add_program(shock_tube_linklist SCENE shock_tube NNPS 2)
legacy_sph_add_program(shear_cavity_linklist SCENE shear_cavity NNPS 2)

# The same programs with bgrid's drop-in in place of direct_find.f and link_list.f: what a user
# does to a Liu & Liu program. legacy_sph_bgrid_program(<name> SCENE <scene> [OWN_KERNEL] ...)
# takes the options of legacy_sph_add_program; OWN_KERNEL takes the drop-in variant that calls
# the program's own kernel routine.
function(legacy_sph_bgrid_program name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "OWN_KERNEL" "" "")
  set(dropin ${BGRID_DROPIN_DIR})
  set(variant ${dropin})
  set(extra ${dropin}/bgrid_dropin.f)
  if(arg_OWN_KERNEL)
    set(variant ${dropin}/own_kernel)
    list(APPEND extra ${variant}/bgrid_own_kernel.f)
  endif()
  cmake_parse_arguments(pass "" "SCENE;NNPS" "PARAMS;REPLACE;SOURCES;LINK" ${arg_UNPARSED_ARGUMENTS})
  if(pass_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "legacy_sph: ${name}: unknown arguments ${pass_UNPARSED_ARGUMENTS}")
  endif()
  legacy_sph_add_program(${name} SCENE ${pass_SCENE} NNPS ${pass_NNPS} PARAMS ${pass_PARAMS}
    REPLACE direct_find.f ${variant}/direct_find.f link_list.f ${variant}/link_list.f
            ${pass_REPLACE}
    SOURCES ${extra} ${pass_SOURCES}
    LINK bgrid_dropin ${pass_LINK})
endfunction()

legacy_sph_bgrid_program(shock_tube_bgrid SCENE shock_tube NNPS 1)
legacy_sph_bgrid_program(shear_cavity_bgrid SCENE shear_cavity NNPS 1)

# The book's program over MPI ranks (legacy_sph/mpi/: shock_tube_mpi, shear_cavity_mpi).
if(BGRID_ENABLE_MPI)
  add_subdirectory(mpi)
endif()
