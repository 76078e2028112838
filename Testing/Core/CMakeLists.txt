# One GoogleTest program per test file Test*.cxx, in folders that mirror Filters/Core's;
# TestMeshes.{h,cxx} (the meshes the tests share) beside them.
include(GoogleTest)
include(HTCoreLayers)
string(REPLACE "|" ";" HT_CORE_FOLDERS "${HT_CORE_LAYERS}")
set(HT_CORE_TESTS)
foreach (folder IN LISTS HT_CORE_FOLDERS)
  file(GLOB folder_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/Test*.cxx")
  list(APPEND HT_CORE_TESTS ${folder_tests})
endforeach ()
foreach (test_source IN LISTS HT_CORE_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} ${test_source} TestMeshes.cxx)
  target_link_libraries(${test_name} PRIVATE HarmonicTransfer::Core GTest::gtest_main)
  target_include_directories(${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${test_name} PRIVATE
    HT_SHARED_DATA_DIR="${HT_SHARED_DATA_DIR}")
  # The map optimization on fandisk takes about 2 minutes on an idle 2-core machine and
  # went past ctest's 600 s on one loaded with three other builds: its own bound.
  set(test_timeout 600)
  if (test_name STREQUAL "TestBijectivityRealMeshes")
    set(test_timeout 1800)
  endif ()
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core TIMEOUT ${test_timeout})
endforeach ()

# The include direction of the core's folders (cmake/HTCoreLayers.cmake): a file includes
# headers of its own folder and of those below it only; Testing/Core mirrors the folders.
add_test(NAME core.include_layers COMMAND "${CMAKE_COMMAND}"
  -DCORE_DIR=${CMAKE_SOURCE_DIR}/Filters/Core -DTESTING_DIR=${CMAKE_CURRENT_SOURCE_DIR}
  -P "${CMAKE_SOURCE_DIR}/cmake/HTCheckCoreLayers.cmake")
set_tests_properties(core.include_layers PROPERTIES LABELS core TIMEOUT 60)
