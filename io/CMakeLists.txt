# geode_io: readers and writers; the only place another format's node order appears.
file(GLOB GEODE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(geode_io STATIC ${GEODE_IO_SOURCES})
target_include_directories(geode_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(geode_io PUBLIC geode_mesher nlohmann_json::nlohmann_json PRIVATE exodus::exodus)
