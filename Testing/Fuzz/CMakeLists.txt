# The promises of the validation + meshing entry point (PrepareSurfaceCheck.h), checked on
# every file of corpus/ by TestFuzzCorpus in every build, and a libFuzzer target that
# searches for inputs breaking them. The fuzzer is built with -DHT_BUILD_FUZZERS=ON (clang);
# the test fuzz.prepare_surface runs it for a bounded time (HT_FUZZ_SECONDS, default 60)
# and is skipped, with a message, in other builds.
include(GoogleTest)
add_library(HarmonicTransferFuzzCheck STATIC PrepareSurfaceCheck.cxx ObjTokenMutator.cxx)
target_link_libraries(HarmonicTransferFuzzCheck PUBLIC HarmonicTransfer::Core)
target_include_directories(HarmonicTransferFuzzCheck PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(TestFuzzCorpus TestFuzzCorpus.cxx)
target_link_libraries(TestFuzzCorpus PRIVATE HarmonicTransferFuzzCheck GTest::gtest_main)
target_compile_definitions(TestFuzzCorpus PRIVATE HT_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
gtest_discover_tests(TestFuzzCorpus DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

set(ht_fuzz_run "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh")
if (HT_BUILD_FUZZERS)
  add_executable(FuzzPrepareSurface FuzzPrepareSurface.cxx)
  target_link_libraries(FuzzPrepareSurface PRIVATE HarmonicTransferFuzzCheck)
  target_link_options(FuzzPrepareSurface PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.prepare_surface
    COMMAND bash "${ht_fuzz_run}" $<TARGET_FILE:FuzzPrepareSurface>
      "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${CMAKE_BINARY_DIR}/Testing/Temporary/fuzz")
else ()
  add_test(NAME fuzz.prepare_surface COMMAND bash "${ht_fuzz_run}" --skip)
endif ()
set_tests_properties(fuzz.prepare_surface PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz TIMEOUT 1800)
