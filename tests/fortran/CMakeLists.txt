# Fortran test programs. Each uses the small check helper and exits non-zero on failure.
add_library(bgrid_test_check STATIC bgrid_test_check.f90)
target_link_libraries(bgrid_test_check PRIVATE bgrid_warnings)

function(bgrid_fortran_test name)
  add_executable(${name} ${name}.f90)
  target_link_libraries(${name} PRIVATE bgrid_fortran bgrid_test_check bgrid_warnings)
  add_test(NAME fortran.${name} COMMAND ${name})
endfunction()

bgrid_fortran_test(test_version)
