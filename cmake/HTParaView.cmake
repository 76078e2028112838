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
# Installed with its headers beside the core's and exported as HarmonicTransfer::Filters
# (HarmonicTransfer-targets.cmake, read by find_package(HarmonicTransfer COMPONENTS Filters)).
vtk_module_build(
  MODULES ${ht_modules}
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${HT_INSTALL_INCLUDEDIR}"
  HEADERS_COMPONENT development
  INSTALL_EXPORT HarmonicTransferFilters
  TARGET_NAMESPACE HarmonicTransfer
  CMAKE_DESTINATION "${HT_INSTALL_CMAKEDIR}"
  PACKAGE HarmonicTransfer)

# HT_BUILD_PLUGIN=OFF leaves out the Python wrapping and the plugin (and their tests):
# the sanitizer build of scripts/test.sh needs only the filters and the CLI.
if (HT_BUILD_PLUGIN)
  # Python: `from harmonictransfer import vtkHTTetrahedralize` in pvpython. Not below
  # CMAKE_INSTALL_LIBDIR: Debian's Python modules are in /usr/lib/python3/dist-packages,
  # where pvpython finds them without PYTHONPATH, also when the libraries are in the
  # multiarch folder.
  set(HT_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
    "Install folder of the harmonictransfer Python package, relative to the prefix")
  vtk_module_wrap_python(
    MODULES ${ht_modules}
    TARGET HarmonicTransferPython
    PYTHON_PACKAGE harmonictransfer
    MODULE_DESTINATION "${HT_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  configure_file("${CMAKE_SOURCE_DIR}/Filters/VTK/harmonictransfer_init.py"
    "${CMAKE_BINARY_DIR}/${HT_PYTHON_DESTINATION}/harmonictransfer/__init__.py" COPYONLY)
  install(FILES "${CMAKE_SOURCE_DIR}/Filters/VTK/harmonictransfer_init.py"
    DESTINATION "${HT_PYTHON_DESTINATION}/harmonictransfer"
    RENAME __init__.py
    COMPONENT python)

  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS ht_plugins
    ENABLE_BY_DEFAULT ON)
  # Installed into /usr, the plugin goes beside Debian's own ParaView plugins
  # (/usr/lib/<multiarch>/paraview-5.11/plugins/HarmonicTransfer); elsewhere, and in the
  # build tree, into lib/paraview-plugins/HarmonicTransfer.
  set(HT_PLUGIN_SUBDIRECTORY "" CACHE STRING
    "Folder below CMAKE_INSTALL_LIBDIR for the plugin's folder HarmonicTransfer (empty: paraview-X.Y/plugins for the prefix /usr, else paraview-plugins)")
  if (HT_PLUGIN_SUBDIRECTORY)
    set(ht_plugin_subdirectory "${HT_PLUGIN_SUBDIRECTORY}")
  elseif (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(ht_plugin_subdirectory "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
  else ()
    set(ht_plugin_subdirectory "paraview-plugins")
  endif ()
  set(HT_PLUGIN_DESTINATION "${CMAKE_INSTALL_LIBDIR}/${ht_plugin_subdirectory}/HarmonicTransfer")
  # ParaView gives the plugin a run path from $ORIGIN to CMAKE_INSTALL_LIBDIR itself.
  paraview_plugin_build(
    PLUGINS ${ht_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${ht_plugin_subdirectory}")
endif ()

add_subdirectory(Apps)
if (HT_BUILD_TESTING)
  add_subdirectory(Testing/Pipeline)
  add_subdirectory(Testing/Install)
endif ()
