paraview_add_plugin(HarmonicTransfer
  VERSION "${PROJECT_VERSION}"
  MODULES HarmonicTransfer::Filters
  SERVER_MANAGER_XML
    Tetrahedralize.xml
    BoundaryPartition.xml
    HarmonicForms.xml
    CuboidMap.xml
    StructureTransfer.xml
    Morph.xml
    HexMesh.xml
    FieldTransfer.xml
    Checkerboard.xml
    Align.xml
  XML_DOCUMENTATION OFF)

# The colour-map presets ship next to the plugin library; ParaView has no way for a plugin
# to register presets itself, so users import the file once (examples/ht_presets.py, or
# the Choose Preset dialog's Import button); see docs/filters.md.
configure_file(HTColorMaps.json "${CMAKE_BINARY_DIR}/${HT_PLUGIN_DESTINATION}/HTColorMaps.json" COPYONLY)
install(FILES HTColorMaps.json DESTINATION "${HT_PLUGIN_DESTINATION}" COMPONENT paraview_plugins)
