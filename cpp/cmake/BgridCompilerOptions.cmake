# Compiler options shared by every bgrid target, carried by interface targets rather than
# directory-wide flags, so that each target states what it needs.

# bgrid_warnings: -Wall -Wextra -Wpedantic -Wshadow for C++, -Wall for gfortran. Warnings are
# kept clean. flang-new (LLVMFlang) accepts no warning option but -Werror and reports every
# other one as unused, so the Fortran -Wall is gfortran's only.
add_library(bgrid_warnings INTERFACE)
target_compile_options(bgrid_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow>
  $<$<AND:$<COMPILE_LANGUAGE:Fortran>,$<Fortran_COMPILER_ID:GNU>>:-Wall>)

# bgrid_exact_fp: no contraction of a*b+c into an FMA, so that the C++ kernels and the Fortran
# kernel round every operation the same way. Every target whose results are compared bit for bit
# links this, the legacy Fortran code included.
add_library(bgrid_exact_fp INTERFACE)
target_compile_options(bgrid_exact_fp INTERFACE
  $<$<COMPILE_LANGUAGE:CXX,Fortran>:-ffp-contract=off>)

# bgrid_native: -march=native when BGRID_NATIVE is on. Correctness never depends on it; when it
# is on, the tests are built (and run) with it too.
add_library(bgrid_native INTERFACE)
if(BGRID_NATIVE)
  target_compile_options(bgrid_native INTERFACE $<$<COMPILE_LANGUAGE:CXX,Fortran>:-march=native>)
endif()

# bgrid_sanitize: the sanitizers of BGRID_SANITIZE (a list for -fsanitize=, e.g.
# address,undefined), for the C++ core and every Fortran target, which also get -fcheck=all
# (bounds, pointers, loop counts). A finding stops the program with a non-zero status
# (-fno-sanitize-recover=all), so that it fails its test. Every target links bgrid_warnings or
# bgrid_exact_fp, so both carry it: executables get the runtime at link time as well.
add_library(bgrid_sanitize INTERFACE)
if(BGRID_SANITIZE)
  string(REPLACE ";" "," bgrid_sanitizers "${BGRID_SANITIZE}")
  target_compile_options(bgrid_sanitize INTERFACE
    $<$<COMPILE_LANGUAGE:CXX,Fortran>:-fsanitize=${bgrid_sanitizers} -fno-sanitize-recover=all
                                      -fno-omit-frame-pointer>
    $<$<AND:$<COMPILE_LANGUAGE:Fortran>,$<Fortran_COMPILER_ID:GNU>>:-fcheck=all>)
  target_link_options(bgrid_sanitize INTERFACE -fsanitize=${bgrid_sanitizers})
endif()
target_link_libraries(bgrid_warnings INTERFACE bgrid_sanitize)
target_link_libraries(bgrid_exact_fp INTERFACE bgrid_sanitize)
