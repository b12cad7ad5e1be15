# make package: impctl_<version>_<arch>.deb, by CPack from what cmake --install installs
# (cmake/install.cmake; docs/install.md). The release build is configured with the prefix /usr,
# so the libraries go to lib/<multiarch> as Debian's do.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME impctl)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}: DB-IC, PB-IC and IM-IC, analysed, simulated, guarded")
set(CPACK_PACKAGE_DESCRIPTION "impctl implements the three feedback implementations of impedance control compared
by Valency and Zacksenhouse (2003) on any serial arm (URDF through Orocos KDL, MJCF through
MuJoCo), with their 1-D accuracy/robustness analysis, contact simulations, a guard, tuning and
sweeps. The package holds the impctl command, the C++ headers and static libraries with a
CMake package (find_package(impctl)) and a pkg-config file, the Python package, and the
shipped scenarios, models and examples under /usr/share/impctl.")
set(CPACK_PACKAGE_CONTACT "impctl developers <impctl@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # impctl_0.2.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# the runtime libraries of the command and the Python module, from their ELF files (dpkg-shlibdeps),
# and what the other installed parts need: the system Python with numpy for the package, and
# the -dev packages the CMake package's targets name (the libraries are static)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3 (>= 3.11), python3-numpy, libeigen3-dev (>= 3.4), libyaml-cpp-dev (>= 0.7), nlohmann-json3-dev (>= 3.10), liborocos-kdl-dev (>= 1.5), libkdl-parser-dev, liburdfdom-dev, libmujoco-dev (>= 2.2.2), libtinyxml2-dev")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_OUTPUT_FILE_PREFIX ${PROJECT_SOURCE_DIR}/build)
include(CPack)
