# mpi.driver_follows_book: legacy_sph/mpi/ replaces the book's main program, time integration and
# step (src/sph.f, src/time_integration.f, src/single_step.f) with its own. Every routine those
# call must be called by the MPI version too, or be one that it replaces on purpose (the list
# below), so that a hook added to the book's step later is not silently missing over MPI.
# Arguments: LEGACY_DIR (legacy_sph/).
cmake_minimum_required(VERSION 3.16)
if(NOT DEFINED LEGACY_DIR)
  message(FATAL_ERROR "driver_calls.cmake needs -DLEGACY_DIR=...")
endif()

# The routines a fixed-form file calls (comment lines, which start with c, C, * or !, skipped).
function(calls_of file out)
  file(STRINGS ${file} lines)
  set(names "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[cC*!]" OR line MATCHES "^[ \t]*!")
      continue()
    endif()
    string(TOLOWER "${line}" line)
    string(REGEX MATCHALL "call +[a-z_0-9]+" found "${line}")
    foreach(c IN LISTS found)
      string(REGEX REPLACE "call +" "" c "${c}")
      list(APPEND names ${c})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES names)
  set(${out} ${names} PARENT_SCOPE)
endfunction()

# What the MPI version calls instead, and why.
set(replaced_output dist_output)          # rank 0 writes from the gathered fields
set(replaced_run_begin dist_run_begin)    # run_begin on one rank after the other
set(replaced_step_done dist_state)        # the guard on the gathered state
set(replaced_direct_find dist_find)       # bgrid_mpi's search
set(replaced_link_list dist_find)
set(replaced_virt_part dist_virt)         # on rank 0, sent to every rank
set(replaced_art_heat dist_begin)         # refused there
set(replaced_wall_slip dist_begin)        # refused there (wall_mirror)
set(replaced_probe_forces dist_begin)     # refused there (probe_speed > 0)
set(replaced_run_fail "")                 # nnps = 3, which the MPI step does not offer

calls_of(${LEGACY_DIR}/mpi/dist_io.f helpers)
set(missing "")
foreach(name sph time_integration single_step)
  calls_of(${LEGACY_DIR}/src/${name}.f book)
  calls_of(${LEGACY_DIR}/mpi/${name}.f mpi)
  list(APPEND mpi ${helpers} dist_begin)
  foreach(c IN LISTS book)
    if(c IN_LIST mpi)
      continue()
    endif()
    if(DEFINED replaced_${c})
      if(replaced_${c} STREQUAL "" OR replaced_${c} IN_LIST mpi)
        continue()
      endif()
    endif()
    list(APPEND missing "src/${name}.f calls ${c}, which legacy_sph/mpi/${name}.f does not")
  endforeach()
endforeach()
if(missing)
  list(JOIN missing "\n  " text)
  message(FATAL_ERROR "The MPI driver no longer follows the book's program:\n  ${text}\n"
    "Add each call to the MPI version (with the ghost updates of what it reads from the other "
    "particle of a pair), or to the list of replaced calls in tests/mpi/driver_calls.cmake.")
endif()
message(STATUS "every call of src/sph.f, src/time_integration.f and src/single_step.f is in "
               "legacy_sph/mpi/ or replaced there")
