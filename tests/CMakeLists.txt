# One test executable per source folder; tests mirror the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

function(geode_test_dir dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  set(name geode_${dir}_tests)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GEODE_MODELS_DIR="${GEODE_MODELS_DIR}"
    GEODE_SAMPLE_DIR="${GEODE_SAMPLE_DIR}"
    GEODE_EXE="$<TARGET_FILE:geode>"
    GEODE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/${dir}/data"
    GEODE_HEXQ="${GEODE_TOOLS_DIR}/hexq.py")
  if(GEODE_SANITIZE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/scripts/lsan.supp")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

geode_test_dir(core geode_mesher)
geode_test_dir(surface geode_mesher)
geode_test_dir(curve geode_mesher)
geode_test_dir(volume geode_geometry geode_mesher)
geode_test_dir(io geode_io geode_mesher)
geode_test_dir(geometry geode_geometry geode_mesher)
geode_test_dir(sheet geode_geometry geode_io geode_mesher)
geode_test_dir(grid geode_io geode_geometry geode_mesher nlohmann_json::nlohmann_json)
if(TARGET geode_grid_tests)
  add_dependencies(geode_grid_tests geode)
endif()
geode_test_dir(volume_map geode_geometry geode_io geode_mesher)
geode_test_dir(volume_sweep geode_geometry geode_io geode_mesher)
geode_test_dir(cli geode_io geode_geometry geode_mesher nlohmann_json::nlohmann_json)
# The CLI tests run the executable and the sample models.
if(TARGET geode_cli_tests)
  add_dependencies(geode_cli_tests geode sample_models)
  # The retry policy's table is unit-tested (tests/cli/retry_policy_test.cpp).
  target_sources(geode_cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/cli/retry_policy.cpp)
endif()
# tests/volume: CAD projection on several threads and the --threads 1 / 2 byte-identity of geode mesh.
if(TARGET geode_volume_tests)
  add_dependencies(geode_volume_tests geode sample_models)
endif()
if(TARGET geode_geometry_tests)
  add_dependencies(geode_geometry_tests sample_models)
endif()

# Analyst-facing output (issue 9): --order 2, the HTML report in headless Chromium, the FreeCAD
# macro under freecadcmd, progress. Tests needing chromium, freecadcmd or python3-meshio/gmsh skip
# when they are absent (scripts/deps.sh installs them).
geode_test_dir(analyst geode_io geode_geometry geode_mesher nlohmann_json::nlohmann_json)
if(TARGET geode_analyst_tests)
  target_sources(geode_analyst_tests PRIVATE ${CMAKE_SOURCE_DIR}/cli/progress.cpp)
  target_compile_definitions(geode_analyst_tests PRIVATE
    GEODE_FREECAD_MACRO="${CMAKE_SOURCE_DIR}/freecad/GeodeMesh.FCMacro")
  add_dependencies(geode_analyst_tests geode sample_models)
endif()
