# Installs bgrid like a library people trust: static and shared libraries, the C and C++
# headers, bgrid.mod under a compiler-specific include folder, the compiler-neutral bgrid.fi, the
# drop-in sources, a CMake package (find_package(bgrid): bgrid::bgrid, bgrid::bgrid_static,
# bgrid::fortran, bgrid::fortran_static, bgrid::dropin, and with MPI bgrid::mpi, bgrid::mpi_static,
# with a version file) and the pkg-config files bgrid.pc, bgrid-fortran.pc and (with MPI)
# bgrid-mpi.pc. The package and the .pc files are relocatable: they find
# the prefix from their own location, so `cmake --install build --prefix <anywhere>` works.
include(CMakePackageConfigHelpers)

set(BGRID_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bgrid)
set(BGRID_DROPIN_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/bgrid/dropin)

# In the package bgrid::bgrid is the shared library and bgrid::bgrid_static the static one.
set_target_properties(bgrid PROPERTIES EXPORT_NAME bgrid_static)
set_target_properties(bgrid_shared PROPERTIES EXPORT_NAME bgrid)
# libbgrid_fortran.so needs libbgrid.so, installed beside it: $ORIGIN finds it there from any
# prefix, since a program's own runpath does not serve the libraries it loads.
if(TARGET bgrid_fortran_shared)
  set_target_properties(bgrid_fortran_shared PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()

# Module bgrid only where the Fortran compiler could build it (fortran/CMakeLists.txt).
set(bgrid_install_targets bgrid bgrid_shared bgrid_dropin)
if(BGRID_FORTRAN_MODULE)
  list(APPEND bgrid_install_targets bgrid_fortran bgrid_fortran_shared)
endif()
# bgrid_mpi where MPI was found (BGRID_ENABLE_MPI): bgrid::mpi (shared, with $ORIGIN to find
# libbgrid.so beside it) and bgrid::mpi_static, bgrid_mpi.h beside bgrid.h, and bgrid-mpi.pc.
if(TARGET bgrid_mpi)
  set_target_properties(bgrid_mpi PROPERTIES EXPORT_NAME mpi INSTALL_RPATH "$ORIGIN")
  set_target_properties(bgrid_mpi_static PROPERTIES EXPORT_NAME mpi_static)
  list(APPEND bgrid_install_targets bgrid_mpi bgrid_mpi_static)
  install(FILES ${PROJECT_SOURCE_DIR}/cpp/mpi/include/bgrid/bgrid_mpi.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bgrid)
endif()
# Module bgrid_mpi (fortran/mpi/) where it was built: bgrid::fortran_mpi (shared, $ORIGIN) and
# bgrid::fortran_mpi_static, bgrid_mpi.mod beside bgrid.mod.
if(TARGET bgrid_fortran_mpi)
  set_target_properties(bgrid_fortran_mpi_shared PROPERTIES INSTALL_RPATH "$ORIGIN")
  list(APPEND bgrid_install_targets bgrid_fortran_mpi bgrid_fortran_mpi_shared)
  install(FILES ${BGRID_FORTRAN_MODULE_DIR}/bgrid_mpi.mod
    DESTINATION ${BGRID_FORTRAN_MODULE_INSTALL_DIR})
endif()
install(TARGETS ${bgrid_install_targets}
  EXPORT bgridTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/include/bgrid
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/cpp/include/bgrid/version.h
              ${PROJECT_SOURCE_DIR}/fortran/bgrid.fi
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bgrid)
# bgrid.fi also beside bgrid.mod, so that one -I serves both forms.
if(BGRID_FORTRAN_MODULE)
  install(FILES ${BGRID_FORTRAN_MODULE_DIR}/bgrid.mod ${PROJECT_SOURCE_DIR}/fortran/bgrid.fi
    DESTINATION ${BGRID_FORTRAN_MODULE_INSTALL_DIR})
endif()
install(DIRECTORY ${BGRID_DROPIN_DIR}/ DESTINATION ${BGRID_DROPIN_INSTALL_DIR}
  FILES_MATCHING PATTERN "*.f")

install(EXPORT bgridTargets NAMESPACE bgrid:: DESTINATION ${BGRID_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/bgridConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bgridConfig.cmake
  INSTALL_DESTINATION ${BGRID_CMAKE_INSTALL_DIR}
  PATH_VARS BGRID_DROPIN_INSTALL_DIR)
# 0.x releases may change the API between minor versions.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bgridConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bgridConfig.cmake ${PROJECT_BINARY_DIR}/bgridConfigVersion.cmake
  DESTINATION ${BGRID_CMAKE_INSTALL_DIR})

# pkg-config: the prefix relative to the .pc file's folder.
file(RELATIVE_PATH BGRID_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" BGRID_PC_TO_PREFIX "${BGRID_PC_TO_PREFIX}")
set(BGRID_PC_LIBS_PRIVATE "-lm -lpthread")
if(BGRID_ENABLE_OPENMP)
  set(BGRID_PC_LIBS_PRIVATE "-lgomp ${BGRID_PC_LIBS_PRIVATE}")
endif()
set(bgrid_pc_files bgrid)
if(BGRID_FORTRAN_MODULE)
  list(APPEND bgrid_pc_files bgrid-fortran)
endif()
foreach(pc IN LISTS bgrid_pc_files)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
if(TARGET bgrid_mpi)
  # mpi.h comes from the MPI's own .pc file where it has one (Open MPI: ompi-c); otherwise
  # programs are compiled with the MPI compiler wrapper (mpicc, mpicxx), which knows it.
  set(BGRID_PC_MPI_REQUIRES "")
  find_program(BGRID_PKG_CONFIG pkg-config)
  mark_as_advanced(BGRID_PKG_CONFIG)
  foreach(mpi_pc ompi-c mpich)
    if(BGRID_PKG_CONFIG AND NOT BGRID_PC_MPI_REQUIRES)
      execute_process(COMMAND ${BGRID_PKG_CONFIG} --exists ${mpi_pc} RESULT_VARIABLE mpi_pc_missing)
      if(NOT mpi_pc_missing)
        set(BGRID_PC_MPI_REQUIRES " ${mpi_pc}")
      endif()
    endif()
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/cpp/mpi/bgrid-mpi.pc.in ${PROJECT_BINARY_DIR}/bgrid-mpi.pc
    @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/bgrid-mpi.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
