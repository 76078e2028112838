# install.tree: `cmake --install` of this build into a temporary prefix, which is then
# moved; from the moved tree alone, pvpython loads the plugin and imports the Python
# package, the CLI parameterizes Data/blob.vtp, and two C++ programs built with
# find_package(HarmonicTransfer COMPONENTS Filters) run (Testing/Install/consumer).
find_program(HT_PVPYTHON pvpython)
if (HT_BUILD_PLUGIN AND HT_PVPYTHON)
  add_test(NAME install.tree
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_install_tree.sh")
  set_tests_properties(install.tree PROPERTIES
    LABELS install
    TIMEOUT 180
    ENVIRONMENT
      "HT_BUILD_DIR=${CMAKE_BINARY_DIR};HT_WORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/install;HT_PVPYTHON=${HT_PVPYTHON};HT_CMAKE=${CMAKE_COMMAND};HT_CXX=${CMAKE_CXX_COMPILER};HT_SURFACE=${CMAKE_SOURCE_DIR}/Data/blob.vtp;HT_INSTALL_BINDIR=${CMAKE_INSTALL_BINDIR};HT_INSTALL_PLUGIN=${HT_PLUGIN_DESTINATION}/HarmonicTransfer.so;HT_INSTALL_PYTHON=${HT_PYTHON_DESTINATION}")
endif ()
