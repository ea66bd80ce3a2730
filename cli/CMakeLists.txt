file(GLOB GEODE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(geode ${GEODE_CLI_SOURCES})
target_link_libraries(geode PRIVATE geode_geometry geode_io geode_mesher CLI11::CLI11
                      nlohmann_json::nlohmann_json)
