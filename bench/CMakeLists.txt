# Benchmarks: heavy runs that print ratios against a baseline, never run by ctest.
add_executable(geode_bench_dice dice.cpp)
target_link_libraries(geode_bench_dice PRIVATE geode_io geode_geometry geode_mesher)

# The search that derived the Geode transition template's connectivity (issue 4); a tool, not a
# test. Compiles the template boundary source directly so it needs only Eigen.
add_executable(geode_template_search template_search/search.cpp
               ${CMAKE_SOURCE_DIR}/mesher/volume/geode/template.cpp)
target_include_directories(geode_template_search PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(geode_template_search PRIVATE Eigen3::Eigen)

# Local untangling and smoothing of a perturbed 1M-hex grid (mesher/volume/improve.h).
add_executable(geode_bench_improve improve.cpp)
target_link_libraries(geode_bench_improve PRIVATE geode_io geode_geometry geode_mesher)

# A CAD volume tessellated by OCCT and written as STL, the triangle-surface input of `geode grid`.
add_executable(geode_cad_to_stl cad_to_stl.cpp)
target_link_libraries(geode_cad_to_stl PRIVATE geode_io geode_geometry)
