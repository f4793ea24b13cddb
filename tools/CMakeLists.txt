file(GLOB tool_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(rodflow ${tool_sources})
target_link_libraries(rodflow PRIVATE rodflow_core minimal_dem CLI11::CLI11 nlohmann_json::nlohmann_json)
