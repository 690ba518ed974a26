# Reports, and does not assert, how many output files of the flang book runs (direct_find) equal
# gfortran's golden files byte for byte. The two compilers may round differently (their libm,
# their code for x**n), so a difference is a finding about the compilers, not a failure; the
# flang.*.bgrid tests assert what bgrid promises: the drop-in equals direct_find under flang.
#   cmake -DWORK=... -DGOLDEN=... -DTUBE_FILES=a,b -DCAVITY_FILES=a,b -P golden_report.cmake
cmake_minimum_required(VERSION 3.25)

set(total 0)
set(same 0)
foreach(scene shock_tube shear_cavity)
  if(scene STREQUAL shock_tube)
    string(REPLACE "," ";" files "${TUBE_FILES}")
  else()
    string(REPLACE "," ";" files "${CAVITY_FILES}")
  endif()
  set(identical "")
  set(different "")
  foreach(f IN LISTS files)
    set(ours ${WORK}/${scene}.direct/data/${f})
    if(NOT EXISTS ${ours} OR NOT EXISTS ${GOLDEN}/${scene}/${f})
      message(FATAL_ERROR "missing ${ours} or ${GOLDEN}/${scene}/${f}")
    endif()
    math(EXPR total "${total} + 1")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${GOLDEN}/${scene}/${f} ${ours}
      RESULT_VARIABLE differ)
    if(differ)
      list(APPEND different ${f})
    else()
      list(APPEND identical ${f})
      math(EXPR same "${same} + 1")
    endif()
  endforeach()
  string(REPLACE ";" " " identical "${identical}")
  string(REPLACE ";" " " different "${different}")
  message(STATUS "${scene}: identical to gfortran's: ${identical}; different: ${different}")
endforeach()
message(STATUS "flang against gfortran's golden files: ${same} of ${total} files identical")
