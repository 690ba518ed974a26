# The install, used from outside: cmake --install into a temporary prefix, then a Liu & Liu
# program and a modern-Fortran example built against it with the README's snippets, once with
# CMake and once with a plain makefile and pkg-config (consumer.cmake).
foreach(mode cmake makefile)
  add_test(NAME install.${mode}_consumer
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
  set_tests_properties(install.${mode}_consumer PROPERTIES TIMEOUT 300 RESOURCE_LOCK install)
endforeach()
