cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's VTK::mpi links MPI::MPI_C.
project(HarmonicTransfer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HT_BUILD_PARAVIEW "Build the VTK filters, the ParaView plugin and the CLI" ON)
option(HT_BUILD_PLUGIN "With HT_BUILD_PARAVIEW: also the ParaView plugin and the Python wrapping" ON)
option(HT_BUILD_TESTING "Build the tests" ON)
# A libFuzzer target (Testing/Fuzz); needs clang. Instruments everything of ours for
# coverage (-fsanitize=fuzzer-no-link); use with HT_SANITIZE=address,undefined.
option(HT_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
option(HT_BUILD_BENCH "Build the timing programs of bench/ (solver_bench; not tests)" ON)
set(HT_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder with the real test meshes (tests using them are skipped when it is absent)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Where things go below the install prefix. The installed tree finds its own parts
# relative to where they are ($ORIGIN run paths, the package config's own folder), so it
# can be moved as a whole.
set(HT_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/HarmonicTransfer")
set(HT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/HarmonicTransfer")
set(HT_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/HarmonicTransfer")

# -DHT_SANITIZE=address,undefined builds everything of ours with those sanitizers
# (run the core tests of such a build: ParaView's own libraries are not instrumented).
set(HT_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined); empty: none")
if (HT_SANITIZE)
  add_compile_options(-fsanitize=${HT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HT_SANITIZE})
endif ()
if (HT_BUILD_FUZZERS)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HT_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TetGen REQUIRED)
find_package(Cholmod)

add_subdirectory(Filters/Core)
if (HT_BUILD_BENCH)
  add_subdirectory(bench)
endif ()

if (HT_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Testing/Core)
  add_subdirectory(Testing/Fuzz)
endif ()

if (HT_BUILD_PARAVIEW)
  include(HTParaView)
endif ()

# The demo state and scripts with the small meshes they read, so that an installed tree
# can run them: LoadState(".../examples/demo_pipeline.pvsm", data_directory=".../Data").
install(DIRECTORY examples Data DESTINATION "${HT_INSTALL_DATADIR}" COMPONENT examples
  PATTERN "__pycache__" EXCLUDE)
install(FILES README.md LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT runtime)

include(HTPackageConfig)
include(HTPackaging)
