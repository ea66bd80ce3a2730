# The project's own sample geometry, written with OCCT by the generator at build time into
# ${CMAKE_BINARY_DIR}/models (see geometry/sample_models.h for what each part is).
add_executable(geode_make_models make_models.cpp)
target_link_libraries(geode_make_models PRIVATE geode_geometry)
set(GEODE_SAMPLE_DIR ${CMAKE_BINARY_DIR}/models CACHE INTERNAL "")
set(GEODE_SAMPLE_FILES box_hole.step cylinder.step l_bracket.step cube_circles.step square_duct.step
    cone.step ring_shaft.step assembly3.step cylinder_stack.step ceiling_block.step
    boss_block.step boss_plate.step)
list(TRANSFORM GEODE_SAMPLE_FILES PREPEND ${GEODE_SAMPLE_DIR}/ OUTPUT_VARIABLE GEODE_SAMPLE_PATHS)
add_custom_command(OUTPUT ${GEODE_SAMPLE_PATHS}
  COMMAND ${GEODE_RUN_ENV} $<TARGET_FILE:geode_make_models> ${GEODE_SAMPLE_DIR}
  DEPENDS geode_make_models
  COMMENT "Writing sample STEP models into ${GEODE_SAMPLE_DIR}")
add_custom_target(sample_models ALL DEPENDS ${GEODE_SAMPLE_PATHS})
