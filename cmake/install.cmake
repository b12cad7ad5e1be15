# cmake --install: the headers, the static libraries (impctl::core and the adapters) with a CMake
# package and a pkg-config file, the impctl command, the Python package, and the shipped models
# and configs under share/impctl (docs/install.md). Included last by the top CMakeLists.txt.
include(CMakePackageConfigHelpers)

set(IMPCTL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/impctl)
install(TARGETS impctl_core impctl_yaml impctl_json impctl_kdl impctl_mujoco impctl_robot_files
        EXPORT impctlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/impctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/impctl/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/impctl)
foreach(adapter yaml json kdl mujoco robot_files)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/adapters/${adapter}/include/impctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT impctlTargets NAMESPACE impctl:: DESTINATION ${IMPCTL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/impctlConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/impctlConfig.cmake INSTALL_DESTINATION ${IMPCTL_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same major.minor is compatible
write_basic_package_version_file(${PROJECT_BINARY_DIR}/impctlConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/impctlConfig.cmake ${PROJECT_BINARY_DIR}/impctlConfigVersion.cmake
        DESTINATION ${IMPCTL_CMAKE_DIR})
# relocatable: the prefix is found from the .pc file's own place (a staged install, any --prefix)
file(RELATIVE_PATH IMPCTL_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
set(IMPCTL_PC_PREFIX "\${pcfiledir}/${IMPCTL_PC_UP}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/impctl.pc.in ${PROJECT_BINARY_DIR}/impctl.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/impctl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(TARGETS impctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the man page (help2man) and the bash completion, both read from impctl's --help
# (tools/cli_extras.py), so that neither falls behind the command line
find_program(IMPCTL_HELP2MAN help2man)
find_program(IMPCTL_PYTHON3_FOR_DOCS NAMES python3 REQUIRED)
set(IMPCTL_EXTRAS ${PROJECT_BINARY_DIR}/cli_extras)
add_custom_command(OUTPUT ${IMPCTL_EXTRAS}/impctl.h2m ${IMPCTL_EXTRAS}/impctl.bash
                   COMMAND ${IMPCTL_PYTHON3_FOR_DOCS} ${PROJECT_SOURCE_DIR}/tools/cli_extras.py $<TARGET_FILE:impctl> ${IMPCTL_EXTRAS}
                   DEPENDS impctl ${PROJECT_SOURCE_DIR}/tools/cli_extras.py
                   COMMENT "impctl's bash completion and man page sections, from its --help" VERBATIM)
set(IMPCTL_EXTRA_FILES ${IMPCTL_EXTRAS}/impctl.bash)
if(IMPCTL_HELP2MAN)
  add_custom_command(OUTPUT ${IMPCTL_EXTRAS}/impctl.1
                     COMMAND ${IMPCTL_HELP2MAN} --no-info --no-discard-stderr
                             --name "impedance control of robot manipulators (DB-IC, PB-IC, IM-IC)"
                             --version-string ${PROJECT_VERSION} --include ${IMPCTL_EXTRAS}/impctl.h2m
                             --output ${IMPCTL_EXTRAS}/impctl.1 $<TARGET_FILE:impctl>
                     DEPENDS impctl ${IMPCTL_EXTRAS}/impctl.h2m
                     COMMENT "impctl's man page (help2man)" VERBATIM)
  list(APPEND IMPCTL_EXTRA_FILES ${IMPCTL_EXTRAS}/impctl.1)
  install(FILES ${IMPCTL_EXTRAS}/impctl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "impctl: no help2man: no man page (Debian: help2man; make test installs it)")
endif()
add_custom_target(impctl_cli_extras ALL DEPENDS ${IMPCTL_EXTRA_FILES})
install(FILES ${IMPCTL_EXTRAS}/impctl.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME impctl)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/models DESTINATION ${CMAKE_INSTALL_DATADIR}/impctl)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples DESTINATION ${CMAKE_INSTALL_DATADIR}/impctl
        FILES_MATCHING PATTERN "*.cpp" PATTERN "*.py" PATTERN "CMakeLists.txt")

if(IMPCTL_BUILD_PYTHON)
  # Debian's system Python reads /usr/lib/python3/dist-packages (not the versioned site-packages)
  set(IMPCTL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
      "where cmake --install puts the Python package, under the prefix")
  install(TARGETS _impctl LIBRARY DESTINATION ${IMPCTL_PYTHON_INSTALL_DIR}/impctl)
  install(FILES ${IMPCTL_PY_SOURCES} DESTINATION ${IMPCTL_PYTHON_INSTALL_DIR}/impctl)
endif()
