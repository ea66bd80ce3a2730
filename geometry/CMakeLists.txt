# geode_geometry: the only library that sees OpenCASCADE. Its headers expose plain data.
file(GLOB GEODE_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(geode_geometry STATIC ${GEODE_GEOMETRY_SOURCES})
target_include_directories(geode_geometry PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(geode_geometry SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(geode_geometry PUBLIC geode_mesher PRIVATE ${GEODE_OCCT_LIBS})
