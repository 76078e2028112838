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

# install.deb: the Debian package that scripts/package-deb.sh made (build-deb/ beside this
# source tree, or HT_DEB_PACKAGE), unpacked with dpkg-deb -x and checked as install.tree
# checks the installed tree (Testing/Install/test_deb.sh). Skipped when there is no
# package, or when it is older than this build's plugin: this build does not make it.
find_program(HT_DPKG_DEB dpkg-deb)
if (HT_BUILD_PLUGIN AND HT_PVPYTHON AND HT_DPKG_DEB)
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE ht_deb_architecture
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(HT_DEB_PACKAGE "${CMAKE_SOURCE_DIR}/build-deb/harmonictransfer_${PROJECT_VERSION}_${ht_deb_architecture}.deb"
    CACHE FILEPATH "The .deb that the install.deb test unpacks and checks (scripts/package-deb.sh makes it)")
  add_test(NAME install.deb
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh" "${HT_DEB_PACKAGE}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/install-deb" "$<TARGET_FILE:HarmonicTransfer>")
  set_tests_properties(install.deb PROPERTIES
    LABELS install
    TIMEOUT 180
    SKIP_RETURN_CODE 77
    ENVIRONMENT "HT_PVPYTHON=${HT_PVPYTHON};HT_CMAKE=${CMAKE_COMMAND};HT_CXX=${CMAKE_CXX_COMPILER}")
endif ()
