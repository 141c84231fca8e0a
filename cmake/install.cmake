# cmake --install BUILD --prefix P: the command, its data and docs, a man page, and the CMake
# package swarmsim (swarmsim::core, swarmsim::fly) with the public headers.
#   P/bin/swarmsim
#   P/share/swarmsim/{models,scenes,campaigns}    (campaigns/ when the source tree has it)
#   P/share/doc/swarmsim/{README.md,docs/}
#   P/share/man/man1/swarmsim.1
#   P/include/swarmsim/{common,scene,plan,peers,planners,model,fly}/*.h
#   P/lib/cmake/swarmsim/                         swarmsimConfig.cmake and its version file
# The quadrotor model is compiled into the binary, and no command reads files from the source
# tree or the working directory: the installed command runs from anywhere.
include(CMakePackageConfigHelpers)

# 1 - The command and its data.
install(TARGETS swarmsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmsim)
if(EXISTS ${PROJECT_SOURCE_DIR}/campaigns)
  install(DIRECTORY campaigns DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmsim
          PATTERN "runs" EXCLUDE)  # the campaign files, not the results of their runs
endif()
# README.md beside docs/, so that its links to docs/*.md resolve.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# 2 - The man page, written from the built binary's help at build time (cmake/man_page.cmake):
# by help2man when found, else as a plain page of the same text.
find_program(SWARMSIM_HELP2MAN help2man)
set(SWARMSIM_MAN_PAGE ${PROJECT_BINARY_DIR}/swarmsim.1)
add_custom_command(OUTPUT ${SWARMSIM_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DSWARMSIM=$<TARGET_FILE:swarmsim> -DOUT=${SWARMSIM_MAN_PAGE}
          -DVERSION=${PROJECT_VERSION} -DHELP2MAN=${SWARMSIM_HELP2MAN}
          -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS swarmsim ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Writing the man page swarmsim.1")
add_custom_target(swarmsim_man ALL DEPENDS ${SWARMSIM_MAN_PAGE})
install(FILES ${SWARMSIM_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# 3 - The libraries: swarmsim::core (scene + plan + peers + registry, what a program embedding
# the planner links) and swarmsim::fly (MJCF + flight); the layers below core are exported too,
# as swarmsim::plan and swarmsim::peers, since core is made of them.
add_library(swarmsim_core_package INTERFACE)
target_link_libraries(swarmsim_core_package INTERFACE swarmsim_planners)
set_target_properties(swarmsim_core PROPERTIES EXPORT_NAME plan)
set_target_properties(swarmsim_peers PROPERTIES EXPORT_NAME peers)
set_target_properties(swarmsim_planners PROPERTIES EXPORT_NAME planners)
set_target_properties(swarmsim_core_package PROPERTIES EXPORT_NAME core)
set_target_properties(swarmsim_fly PROPERTIES EXPORT_NAME fly)
install(TARGETS swarmsim_core swarmsim_peers swarmsim_planners swarmsim_core_package swarmsim_fly
        EXPORT swarmsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# 4 - Their headers, with the include paths of the source tree under include/swarmsim
# (#include "plan/swarm_planner.h"), and the configured version header.
foreach(layer common scene plan peers planners model fly)
  install(DIRECTORY src/${layer} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmsim
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/src/common/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmsim/common)

# 5 - The package: targets, config with the dependencies they need, version (SameMajorVersion).
set(SWARMSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/swarmsim)
install(EXPORT swarmsimTargets NAMESPACE swarmsim:: DESTINATION ${SWARMSIM_CMAKE_DIR})
configure_package_config_file(cmake/swarmsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/swarmsimConfig.cmake INSTALL_DESTINATION ${SWARMSIM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmsimConfig.cmake
              ${PROJECT_BINARY_DIR}/swarmsimConfigVersion.cmake
        DESTINATION ${SWARMSIM_CMAKE_DIR})
