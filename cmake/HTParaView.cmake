# The VTK module of filters, its Python wrapping, the ParaView plugin and the CLI.
# An explicit COMPONENTS list keeps ParaView from looking for Qt.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager ProcessXML WrapClientServer)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES "${CMAKE_SOURCE_DIR}/Filters/VTK/vtk.module"
  REQUEST_MODULES HarmonicTransfer::Filters
  PROVIDES_MODULES ht_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${ht_modules}
  INSTALL_HEADERS OFF
  PACKAGE HarmonicTransfer)

# HT_BUILD_PLUGIN=OFF leaves out the Python wrapping and the plugin (and their tests):
# the sanitizer build of scripts/test.sh needs only the filters and the CLI.
if (HT_BUILD_PLUGIN)
  # Python: `from harmonictransfer import vtkHTTetrahedralize` in pvpython.
  set(HT_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
  vtk_module_wrap_python(
    MODULES ${ht_modules}
    TARGET HarmonicTransferPython
    PYTHON_PACKAGE harmonictransfer
    MODULE_DESTINATION "${HT_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  file(WRITE "${CMAKE_BINARY_DIR}/${HT_PYTHON_DESTINATION}/harmonictransfer/__init__.py"
    "\"\"\"HarmonicTransfer VTK filters (cuboid maps by harmonic 1-forms).\"\"\"\nfrom .HarmonicTransferFilters import *\n")

  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS ht_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${ht_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins")
endif ()

add_subdirectory(Apps)
if (HT_BUILD_TESTING)
  add_subdirectory(Testing/Pipeline)
endif ()
