# `cpack -G DEB` in a build configured with -DCMAKE_INSTALL_PREFIX=/usr: one package with
# the CLI, the libraries, the plugin beside Debian's own ParaView plugins, the Python
# package in /usr/lib/python3/dist-packages, the headers and the CMake package config.
# scripts/package-deb.sh makes such a build and checks the package.
set(CPACK_PACKAGE_NAME "harmonictransfer")
set(CPACK_PACKAGE_VENDOR "HarmonicTransfer")
set(HT_PACKAGE_MAINTAINER "HarmonicTransfer developers <noreply@invalid>" CACHE STRING
  "The Maintainer field of the .deb")
set(CPACK_PACKAGE_CONTACT "${HT_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Cuboid maps of solids by harmonic 1-forms, and interior structure transfer (ParaView plugin, library, CLI)")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_LICENSE "AGPL-3.0-or-later")
# dpkg-shlibdeps finds the Debian packages of the libraries we link (ParaView's VTK,
# TetGen, SuiteSparse, hypre); our own, which the package carries, it finds in the build.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Debian's shlibs for ParaView pin the exact ParaView version the plugin was built with.
# pvpython and the Python side of VTK are in a package of their own.
if (HT_BUILD_PLUGIN)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-paraview")
endif ()
# Only C++ users of the installed headers need Eigen.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev")
set(CPACK_STRIP_FILES ON)
# The install destinations are fixed when CMake configures; a package made from a build
# configured for another prefix would put the plugin and libraries where Debian's
# ParaView does not look.
set(HT_CPACK_CONFIGURED_PREFIX "${CMAKE_INSTALL_PREFIX}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/HTCPackOptions.cmake.in"
  "${CMAKE_BINARY_DIR}/HTCPackOptions.cmake" @ONLY)
set(CPACK_PROJECT_CONFIG_FILE "${CMAKE_BINARY_DIR}/HTCPackOptions.cmake")
include(CPack)
