# find_package(HarmonicTransfer) for C++ users of the installed tree: the target
# HarmonicTransfer::Core (the VTK-free library and its headers). Its private libraries
# (TetGen, CHOLMOD, hypre) are linked into the shared library, so a consumer needs only
# Eigen, which the core's headers use.
include(CMakePackageConfigHelpers)
install(EXPORT HarmonicTransferTargets
  NAMESPACE HarmonicTransfer::
  FILE HarmonicTransferTargets.cmake
  DESTINATION "${HT_INSTALL_CMAKEDIR}"
  COMPONENT development)
# The build tree's copy: vtk_module_build exports HarmonicTransfer::Filters from the build
# tree too, and CMake wants every target it links (the core) in an export of the build tree.
export(EXPORT HarmonicTransferTargets
  NAMESPACE HarmonicTransfer::
  FILE "${CMAKE_BINARY_DIR}/${HT_INSTALL_CMAKEDIR}/HarmonicTransferTargets.cmake")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/HarmonicTransferConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/cmake/HarmonicTransferConfig.cmake"
  INSTALL_DESTINATION "${HT_INSTALL_CMAKEDIR}")
# 0.x: a new minor version may change the interface.
write_basic_package_version_file("${CMAKE_BINARY_DIR}/cmake/HarmonicTransferConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/cmake/HarmonicTransferConfig.cmake"
  "${CMAKE_BINARY_DIR}/cmake/HarmonicTransferConfigVersion.cmake"
  DESTINATION "${HT_INSTALL_CMAKEDIR}"
  COMPONENT development)
