# geode: CAD-integrated all-hexahedral mesher. AGPL-3.0-or-later (TetGen is AGPL).
cmake_minimum_required(VERSION 3.22)
project(geode VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GEODE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEODE_BUILD_TESTS "Build the test suite" ON)
set(GEODE_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH
    "Folder of third-party CAD models read in place by tests and benchmarks (skipped when absent)")
set(GEODE_TOOLS_DIR "${CMAKE_SOURCE_DIR}/../shared/tools" CACHE PATH
    "Folder of the independent checker hexq.py (tests that need it skip when absent)")

add_compile_options(-Wall -Wextra)
if(GEODE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # OCCT's static allocations live to exit: suppress its leaks when running our programs.
  set(GEODE_RUN_ENV ${CMAKE_COMMAND} -E env
      LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/scripts/lsan.supp)
endif()

# --- dependencies (Debian 12 packages; see scripts/setup.sh and ../shared/TOOLCHAIN.md) ---
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCASCADE REQUIRED)
# OCCT's imported targets carry no include directories, and OpenCASCADE_CXX_FLAGS holds -std=c++0x:
# add the includes as SYSTEM on geometry/ only and never apply its flags.
set(GEODE_OCCT_LIBS TKernel TKMath TKG3d TKG2d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO
    TKBool TKShHealing TKMesh TKXSBase TKSTEP TKIGES TKXCAF TKXDESTEP TKLCAF TKCAF TKCDF TKOffset)

find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
add_library(tetgen::tetgen UNKNOWN IMPORTED)
set_target_properties(tetgen::tetgen PROPERTIES IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}" INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

find_path(EXODUS_INCLUDE_DIR exodusII.h REQUIRED)
find_library(EXODUS_LIBRARY exoIIv2c REQUIRED)
add_library(exodus::exodus UNKNOWN IMPORTED)
set_target_properties(exodus::exodus PROPERTIES IMPORTED_LOCATION "${EXODUS_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${EXODUS_INCLUDE_DIR}")

add_subdirectory(mesher)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(models)
add_subdirectory(bench)

if(GEODE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
