# VTK-level pipeline tests (the filters chained as the CLI and ParaView chain them), the
# CLI's behaviour on bad input, and pvpython tests of the plugin.
include(GoogleTest)
add_executable(TestPipeline TestPipeline.cxx)
target_link_libraries(TestPipeline PRIVATE HarmonicTransferApp GTest::gtest_main VTK::IOXML VTK::FiltersSources VTK::FiltersGeneral
  VTK::FiltersVerdict)
target_compile_definitions(TestPipeline PRIVATE HT_SHARED_DATA_DIR="${HT_SHARED_DATA_DIR}")
gtest_discover_tests(TestPipeline DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline)

# The Cuboid Map filter on a constructed mesh its repair must refine (Testing/Core's
# BumpedCube): the refined output and its interpolated point arrays.
add_executable(TestRefinementPipeline TestRefinementPipeline.cxx ../Core/TestMeshes.cxx)
target_link_libraries(TestRefinementPipeline PRIVATE HarmonicTransferApp GTest::gtest_main)
target_include_directories(TestRefinementPipeline PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_compile_definitions(TestRefinementPipeline PRIVATE HT_SHARED_DATA_DIR="${HT_SHARED_DATA_DIR}")
gtest_discover_tests(TestRefinementPipeline DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline)

add_executable(TestPartitionFilter TestPartitionFilter.cxx)
target_link_libraries(TestPartitionFilter PRIVATE HarmonicTransferApp GTest::gtest_main
  VTK::CommonTransforms VTK::CommonExecutionModel)
gtest_discover_tests(TestPartitionFilter DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline)

add_executable(TestTransfer TestTransfer.cxx)
target_link_libraries(TestTransfer PRIVATE HarmonicTransferApp GTest::gtest_main VTK::IOXML
  VTK::FiltersSources VTK::FiltersGeneral VTK::FiltersCore VTK::CommonExecutionModel)
target_compile_definitions(TestTransfer PRIVATE HT_SHARED_DATA_DIR="${HT_SHARED_DATA_DIR}"
  HT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/Data")
gtest_discover_tests(TestTransfer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS transfer)

add_executable(TestCorrespondence TestCorrespondence.cxx)
target_link_libraries(TestCorrespondence PRIVATE HarmonicTransferApp GTest::gtest_main VTK::IOXML
  VTK::FiltersSources VTK::FiltersGeneral VTK::FiltersCore VTK::CommonTransforms VTK::CommonExecutionModel)
target_compile_definitions(TestCorrespondence PRIVATE HT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/Data"
  HT_SHARED_DATA_DIR="${HT_SHARED_DATA_DIR}")
gtest_discover_tests(TestCorrespondence DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "transfer;correspondence")

add_executable(TestProgress TestProgress.cxx)
target_link_libraries(TestProgress PRIVATE HarmonicTransfer::Filters GTest::gtest_main VTK::FiltersSources
  VTK::FiltersGeneral VTK::CommonExecutionModel)
gtest_discover_tests(TestProgress DISCOVERY_TIMEOUT 60 PROPERTIES LABELS progress)

add_executable(TestBadInput TestBadInput.cxx)
target_link_libraries(TestBadInput PRIVATE HarmonicTransferApp GTest::gtest_main VTK::FiltersSources
  VTK::CommonExecutionModel)
target_compile_definitions(TestBadInput PRIVATE HT_BAD_INPUT_DIR="${CMAKE_SOURCE_DIR}/Testing/BadInput")
gtest_discover_tests(TestBadInput DISCOVERY_TIMEOUT 60 PROPERTIES LABELS badinput)

add_test(NAME cli.bad_input_corpus
  COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/BadInput/run_bad_inputs.sh" $<TARGET_FILE:harmonic-transfer>)
set_tests_properties(cli.bad_input_corpus PROPERTIES LABELS "cli;badinput")
add_test(NAME cli.bench_smoke
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_bench_smoke.sh" $<TARGET_FILE:harmonic-transfer>
    "${CMAKE_SOURCE_DIR}/Data/blob.vtp")
set_tests_properties(cli.bench_smoke PROPERTIES LABELS cli)

add_test(NAME cli.progress_line
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_progress.sh" $<TARGET_FILE:harmonic-transfer>
    "${CMAKE_SOURCE_DIR}/Data/blob.vtp")
set_tests_properties(cli.progress_line PROPERTIES LABELS cli)

add_test(NAME cli.memory_guard
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_memory_guard.sh" $<TARGET_FILE:harmonic-transfer>
    "${CMAKE_SOURCE_DIR}/Data/blob.vtp")
set_tests_properties(cli.memory_guard PROPERTIES LABELS cli)
add_test(NAME cli.optimize_time_limit
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_optimize_time_limit.sh" $<TARGET_FILE:harmonic-transfer>
    "${CMAKE_SOURCE_DIR}/Data/blob.vtp")
set_tests_properties(cli.optimize_time_limit PROPERTIES LABELS cli)
add_test(NAME cli.newton_solver
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_newton_solver.sh" $<TARGET_FILE:harmonic-transfer>
    "${CMAKE_SOURCE_DIR}/Data/blob.vtp")
set_tests_properties(cli.newton_solver PROPERTIES LABELS cli)
add_test(NAME cli.short_edges
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_short_edges.sh" $<TARGET_FILE:harmonic-transfer>)
set_tests_properties(cli.short_edges PROPERTIES LABELS cli)
add_test(NAME cli.transfer_correspondence
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_transfer_correspondence.sh" $<TARGET_FILE:harmonic-transfer>)
set_tests_properties(cli.transfer_correspondence PROPERTIES LABELS "cli;correspondence")
add_test(NAME cli.bad_inputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_bad_inputs.sh" $<TARGET_FILE:harmonic-transfer>)
add_test(NAME cli.partition_options
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_partition_options.sh" $<TARGET_FILE:harmonic-transfer>)
set_tests_properties(cli.partition_options PROPERTIES LABELS cli)
foreach(part blob bunny)
  add_test(NAME cli.frame_given_${part}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_frame_given.sh" $<TARGET_FILE:harmonic-transfer>
      "${CMAKE_SOURCE_DIR}/Data/blob.vtp" "${HT_SHARED_DATA_DIR}" ${part})
  set_tests_properties(cli.frame_given_${part} PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
endforeach()
add_test(NAME cli.parameterize_bunny
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_parameterize.sh" $<TARGET_FILE:harmonic-transfer>
    "${HT_SHARED_DATA_DIR}")
set_tests_properties(cli.parameterize_bunny PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
set_tests_properties(cli.bad_inputs PROPERTIES LABELS cli)
add_test(NAME cli.bijectivity_repair
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_bijectivity_repair.sh" $<TARGET_FILE:harmonic-transfer>
    "${HT_SHARED_DATA_DIR}")
set_tests_properties(cli.bijectivity_repair PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
add_test(NAME cli.repair_scan_bunny
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../CLI/test_scan_repair.sh" $<TARGET_FILE:harmonic-transfer>
    "${HT_SHARED_DATA_DIR}")
set_tests_properties(cli.repair_scan_bunny PROPERTIES SKIP_RETURN_CODE 77 LABELS "cli;badinput")

find_program(HT_PVPYTHON pvpython)
find_program(HT_XVFB_RUN xvfb-run)
if (HT_BUILD_PLUGIN AND HT_PVPYTHON AND HT_XVFB_RUN)
  set(ht_python_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${HT_PYTHON_DESTINATION}"
    "HT_PLUGIN=$<TARGET_FILE:HarmonicTransfer>"
    "HT_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
  add_test(NAME python.plugin_pipeline
    COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/xvfb-run-retry.sh" "${HT_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_plugin_pipeline.py")
  add_test(NAME python.morph_animation
    COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/xvfb-run-retry.sh" "${HT_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_morph_animation.py")
  add_test(NAME python.wrapped_module
    COMMAND "${HT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_wrapped_module.py")
  add_test(NAME python.partition_controls
    COMMAND "${HT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_partition_controls.py")
  set_tests_properties(python.partition_controls PROPERTIES ENVIRONMENT "${ht_python_env}" LABELS python)
  add_test(NAME python.align
    COMMAND "${HT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_align.py")
  set_tests_properties(python.align PROPERTIES ENVIRONMENT "${ht_python_env}" LABELS "python;correspondence")
  set_tests_properties(python.plugin_pipeline python.morph_animation python.wrapped_module PROPERTIES
    ENVIRONMENT "${ht_python_env}" LABELS python)
  # Tests that start an X server run one at a time (each a whole ParaView; each its own display,
  # scripts/xvfb-run-retry.sh).
  set_tests_properties(python.plugin_pipeline python.morph_animation PROPERTIES RESOURCE_LOCK xserver)
  add_test(NAME python.checkerboard_render
    COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/xvfb-run-retry.sh" "${HT_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_checkerboard_render.py")
  add_test(NAME python.state_file
    COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/xvfb-run-retry.sh" "${HT_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/test_state_file.py")
  set_tests_properties(python.checkerboard_render python.state_file PROPERTIES
    ENVIRONMENT "${ht_python_env}" LABELS python RESOURCE_LOCK xserver)
  find_program(HT_PVBATCH pvbatch)
  find_program(HT_MPIEXEC mpiexec)
  if (HT_PVBATCH AND HT_MPIEXEC)
    add_test(NAME python.mpi_pvbatch
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../Python/run_parallel_test.sh" "$<TARGET_FILE:HarmonicTransfer>"
        "${CMAKE_SOURCE_DIR}/Data" "${CMAKE_BINARY_DIR}/Testing/Temporary/parallel")
    set_tests_properties(python.mpi_pvbatch PROPERTIES LABELS "python;mpi" TIMEOUT 400 RESOURCE_LOCK xserver)
  endif ()
  find_program(HT_PARAVIEW paraview)
  if (HT_PARAVIEW)
    # The user's journeys in the real application (Testing/GUI, docs/user-guide.md); the
    # screenshots stay in Testing/Temporary/gui_<journey>.
    foreach (journey parameterize morph transfer progress)
      add_test(NAME gui.${journey}
        COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/GUI/run_gui_test.sh"
          "$<TARGET_FILE_DIR:HarmonicTransfer>" "${CMAKE_BINARY_DIR}/Testing/Temporary/gui_${journey}"
          journey_${journey}.py)
      set_tests_properties(gui.${journey} PROPERTIES LABELS gui TIMEOUT 400 RESOURCE_LOCK xserver)
    endforeach ()
    # Journeys 1, 2 and 3 clicked on the real widgets: QtTesting XML played by paraview
    # --test-script (Testing/GUI/xml_*.xml, run_xml_test.sh), the views compared with the
    # images in Testing/GUI/Baseline (threshold: vtkTesting's image error, 0 when run twice
    # here, 94 with v chosen instead of u).
    add_test(NAME gui.xml_parameterize
      COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/GUI/run_xml_test.sh" "$<TARGET_FILE_DIR:HarmonicTransfer>"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/gui_xml_parameterize" xml_parameterize.xml xml_parameterize.png 10)
    add_test(NAME gui.xml_morph
      COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/GUI/run_xml_test.sh" "$<TARGET_FILE_DIR:HarmonicTransfer>"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/gui_xml_morph" xml_morph.xml - 10)
    # Journey 3 clicked: Group Datasets on two Pipeline Browser selections (a click, a
    # Ctrl+click), HT Structure Transfer's and HT Field Transfer's inputs chosen in their
    # input dialogs, HT Hex Mesh; the arranged view compared with Baseline/xml_transfer.png
    # by a <pqcompareview>.
    add_test(NAME gui.xml_transfer
      COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/GUI/run_xml_test.sh" "$<TARGET_FILE_DIR:HarmonicTransfer>"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/gui_xml_transfer" xml_transfer.xml - 10)
    # Journey 4's progress: the status bar's progress bar grabbed while HT Cuboid Map runs
    # from the Apply button.
    add_test(NAME gui.xml_progress
      COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/GUI/run_xml_test.sh" "$<TARGET_FILE_DIR:HarmonicTransfer>"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/gui_xml_progress" xml_progress.xml - 10)
    set_tests_properties(gui.xml_parameterize gui.xml_morph gui.xml_transfer gui.xml_progress PROPERTIES
      LABELS "gui;xml" TIMEOUT 200 RESOURCE_LOCK xserver)
  endif ()
elseif (HT_BUILD_PLUGIN)
  message(WARNING "pvpython or xvfb-run not found: the Python tests are not added")
endif ()
