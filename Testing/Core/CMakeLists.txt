# One GoogleTest program per test file Test*.cxx.
include(GoogleTest)
file(GLOB HT_CORE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
list(REMOVE_ITEM HT_CORE_TESTS "${CMAKE_CURRENT_SOURCE_DIR}/TestMeshes.cxx")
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
