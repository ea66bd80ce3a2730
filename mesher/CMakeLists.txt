# geode_mesher: std + Eigen (+ TBB for threads, TetGen behind mesher/volume/geode/tet_mesher).
# No OCCT here: the CAD is reached through mesher/core/cad_query.h.
file(GLOB_RECURSE GEODE_MESHER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(geode_mesher STATIC ${GEODE_MESHER_SOURCES})
# GLPK: the interval assignment integer program (mesher/curve/intervals.cpp).
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
target_include_directories(geode_mesher SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(geode_mesher PRIVATE ${GLPK_LIBRARY})
target_include_directories(geode_mesher PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(geode_mesher PUBLIC Eigen3::Eigen TBB::tbb PRIVATE tetgen::tetgen)
