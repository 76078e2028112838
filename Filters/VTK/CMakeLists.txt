set(classes
  vtkHTTetrahedralize
  vtkHTBoundaryPartition
  vtkHTHarmonicForms
  vtkHTCuboidMap
  vtkHTStructureTransfer
  vtkHTMorph
  vtkHTHexMesh
  vtkHTFieldTransfer
  vtkHTCheckerboard
  vtkHTAlign)

vtk_module_add_module(HarmonicTransfer::Filters
  CLASSES ${classes}
  SOURCES vtkHTCoreAdapter.cxx vtkHTCuboidCorrespondence.cxx vtkHTParallel.cxx
  PRIVATE_HEADERS vtkHTCoreAdapter.h vtkHTCuboidCorrespondence.h vtkHTParallel.h)
vtk_module_link(HarmonicTransfer::Filters PRIVATE HarmonicTransfer::Core)
