# The VTK-free numerical core: Eigen, TetGen and (optionally) CHOLMOD and hypre only.
# One folder per stage of the pipeline (cmake/HTCoreLayers.cmake gives their order; each
# folder's README.md says what it computes and what it uses), built into one library.
# Every folder is on the include path: files include each other by bare name.
include(HTCoreLayers)
string(REPLACE "|" ";" HT_CORE_FOLDERS "${HT_CORE_LAYERS}")
set(HT_CORE_SOURCES)
set(HT_CORE_HEADERS)
set(HT_CORE_BUILD_INCLUDES)
foreach (folder IN LISTS HT_CORE_FOLDERS)
  file(GLOB folder_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cxx")
  file(GLOB folder_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h")
  list(APPEND HT_CORE_SOURCES ${folder_sources})
  list(APPEND HT_CORE_HEADERS ${folder_headers})
  list(APPEND HT_CORE_BUILD_INCLUDES "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}>")
endforeach ()
add_library(HarmonicTransferCore SHARED ${HT_CORE_SOURCES})
add_library(HarmonicTransfer::Core ALIAS HarmonicTransferCore)
target_include_directories(HarmonicTransferCore PUBLIC
  ${HT_CORE_BUILD_INCLUDES}
  "$<INSTALL_INTERFACE:${HT_INSTALL_INCLUDEDIR}>")
target_link_libraries(HarmonicTransferCore PUBLIC Eigen3::Eigen PRIVATE TetGen::TetGen ${CMAKE_DL_LIBS})
# The headers use C++17; consumers of the installed library get it from the target.
target_compile_features(HarmonicTransferCore PUBLIC cxx_std_17)
if (Cholmod_FOUND)
  target_link_libraries(HarmonicTransferCore PRIVATE Cholmod::Cholmod)
  target_compile_definitions(HarmonicTransferCore PRIVATE HT_HAVE_CHOLMOD)
endif ()

# hypre (Debian libhypre-dev) ships no CMake config; it is built with MPI, which it
# needs at run time too. Without either the solver falls back to CHOLMOD.
option(HT_USE_HYPRE "Use hypre's BoomerAMG for large Dirichlet solves when found" ON)
if (HT_USE_HYPRE)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY NAMES HYPRE)
  mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
  find_package(MPI COMPONENTS C)
  if (HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_C_FOUND)
    message(STATUS "hypre: ${HYPRE_LIBRARY}")
    target_include_directories(HarmonicTransferCore PRIVATE "${HYPRE_INCLUDE_DIR}")
    target_link_libraries(HarmonicTransferCore PRIVATE "${HYPRE_LIBRARY}" MPI::MPI_C)
    target_compile_definitions(HarmonicTransferCore PRIVATE HT_HAVE_HYPRE)
  else ()
    message(STATUS "hypre or MPI not found: Dirichlet solves use CHOLMOD / Eigen only")
  endif ()
endif ()
set_target_properties(HarmonicTransferCore PROPERTIES
  OUTPUT_NAME HarmonicTransferCore
  EXPORT_NAME Core)

# CGAL (Debian libcgal-dev, header-only with Boost, GMP, MPFR) for the optional
# self-intersection repair. Only SelfIntersectionRepair.cxx includes it: CGAL headers
# compile slowly.
option(HT_USE_CGAL "Build the self-intersection repair with CGAL when found" ON)
if (HT_USE_CGAL)
  find_path(CGAL_INCLUDE_DIR CGAL/version.h)
  find_path(HT_BOOST_INCLUDE_DIR boost/version.hpp)
  find_library(GMP_LIBRARY gmp)
  find_library(MPFR_LIBRARY mpfr)
  mark_as_advanced(CGAL_INCLUDE_DIR HT_BOOST_INCLUDE_DIR GMP_LIBRARY MPFR_LIBRARY)
  if (CGAL_INCLUDE_DIR AND HT_BOOST_INCLUDE_DIR AND GMP_LIBRARY AND MPFR_LIBRARY)
    message(STATUS "CGAL: ${CGAL_INCLUDE_DIR} (self-intersection repair enabled)")
    set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/Surface/SelfIntersectionRepair.cxx"
      PROPERTIES COMPILE_DEFINITIONS HT_HAVE_CGAL)
    target_link_libraries(HarmonicTransferCore PRIVATE "${MPFR_LIBRARY}" "${GMP_LIBRARY}")
  else ()
    message(STATUS "CGAL, Boost, GMP or MPFR not found: no self-intersection repair")
  endif ()
endif ()

# Installed for find_package(HarmonicTransfer) (cmake/HTPackageConfig.cmake). The headers
# include each other by bare name, so they are installed together into one folder (the
# test core.include_layers keeps their names distinct).
install(TARGETS HarmonicTransferCore EXPORT HarmonicTransferTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
install(FILES ${HT_CORE_HEADERS} DESTINATION "${HT_INSTALL_INCLUDEDIR}" COMPONENT development)
