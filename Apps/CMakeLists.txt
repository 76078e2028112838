# The pipeline driver shared by the CLI, the benchmark and the pipeline tests: option
# parsing, JSON, the filters run in order, progress, VTK's messages, reading and writing.
add_library(HarmonicTransferApp STATIC
  CommandLine.cxx
  FieldData.cxx
  JsonWriter.cxx
  MessageCollector.cxx
  Pipeline.cxx
  ProgressLine.cxx
  SurfaceIO.cxx)
target_include_directories(HarmonicTransferApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(HarmonicTransferApp PUBLIC
  HarmonicTransfer::Filters
  HarmonicTransfer::Core
  VTK::CommonCore
  VTK::CommonDataModel
  PRIVATE
  VTK::FiltersGeometry
  VTK::IOGeometry
  VTK::IOPLY
  VTK::IOXML
  VTK::IOLegacy)

# main, and one file per command.
add_executable(harmonic-transfer harmonic-transfer.cxx
  ParameterizeCommand.cxx
  TransferCommand.cxx
  BenchCommand.cxx)
target_link_libraries(harmonic-transfer PRIVATE HarmonicTransferApp)

# The installed program finds our libraries relative to itself.
file(RELATIVE_PATH ht_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(harmonic-transfer PROPERTIES INSTALL_RPATH "$ORIGIN/${ht_bin_to_lib}")
install(TARGETS harmonic-transfer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
