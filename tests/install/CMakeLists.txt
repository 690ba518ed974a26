# The install, used from outside: cmake --install into a temporary prefix, then a Liu & Liu
# program and a modern-Fortran example built against it with the README's snippets, once with
# CMake and once with a plain makefile and pkg-config (consumer.cmake); and a Liu & Liu program
# laid out like a real one (main program in app/, routines and param.inc in src/, .f90, .for and
# .F sources beside the .f ones) built with the README's snippets for several folders and run
# from an empty environment against the same program with its own direct_find.f and link_list.f
# (real_layout.cmake).

# legacy_sph's source list, as its CMakeLists.txt has it, so that the layouts follow it.
set(install_legacy_args "")
if(DEFINED LEGACY_SPH_MAIN AND DEFINED LEGACY_SPH_SOURCES)
  string(REPLACE ";" "," install_legacy_sources "${LEGACY_SPH_SOURCES}")
  set(install_legacy_args -DLEGACY_MAIN=${LEGACY_SPH_MAIN}
                          -DLEGACY_SOURCES=${install_legacy_sources})
endif()

foreach(mode cmake makefile)
  add_test(NAME install.${mode}_consumer
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode}
            ${install_legacy_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
  set_tests_properties(install.${mode}_consumer PROPERTIES TIMEOUT 300 RESOURCE_LOCK install)
  add_test(NAME install.real_layout_${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/real_layout_${mode}
            ${install_legacy_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/real_layout.cmake)
  set_tests_properties(install.real_layout_${mode} PROPERTIES TIMEOUT 300 RESOURCE_LOCK install)
endforeach()

# bgrid added with add_subdirectory by a project on a machine view without GoogleTest and
# nanoflann: its tests and benchmarks stay off, and bgrid::bgrid and bgrid::fortran link and run
# (subdirectory_consumer.cmake).
add_test(NAME install.add_subdirectory_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/subdirectory_consumer
          -DCXX=${CMAKE_CXX_COMPILER} -DFortran=${CMAKE_Fortran_COMPILER}
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory_consumer.cmake)
set_tests_properties(install.add_subdirectory_consumer PROPERTIES TIMEOUT 900)
