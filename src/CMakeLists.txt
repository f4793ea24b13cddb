# rodflow_core: one static library per module (arrows point one way:
# report/fit/analysis/io -> schema -> geometry), gathered in the rodflow_core interface target.
function(rodflow_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rodflow/${name}/*.cpp")
  if(sources)
    add_library(rodflow_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()  # a module with headers only (or not yet written)
    add_library(rodflow_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(rodflow_${name} ${scope} "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(rodflow_${name} ${scope} ${M_DEPS})
endfunction()

rodflow_module(common DEPS nlohmann_json::nlohmann_json)
rodflow_module(geometry DEPS rodflow_common)
rodflow_module(schema DEPS rodflow_geometry Eigen3::Eigen)
target_include_directories(rodflow_schema PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(rodflow_schema PUBLIC ${HDF5_LIBRARIES})
rodflow_module(scene DEPS rodflow_geometry tomlplusplus::tomlplusplus)
rodflow_module(io DEPS rodflow_schema rodflow_scene ZLIB::ZLIB tomlplusplus::tomlplusplus)
rodflow_module(analysis DEPS rodflow_schema GSL::gsl Eigen3::Eigen)
rodflow_module(fit DEPS rodflow_common rodflow_schema GSL::gsl Ceres::ceres Eigen3::Eigen)
rodflow_module(report DEPS rodflow_common rodflow_analysis nlohmann_json::nlohmann_json)
# bench: verification runs of the accuracy and stability benchmarks (minimal_dem + analysis + fit).
rodflow_module(bench DEPS rodflow_analysis rodflow_fit rodflow_report minimal_dem)
# run: one minimal_dem run streamed to its trajectory (`rodflow simulate`).
rodflow_module(run DEPS rodflow_common rodflow_schema rodflow_scene minimal_dem)
rodflow_module(campaign DEPS rodflow_common rodflow_geometry rodflow_schema rodflow_scene rodflow_report tomlplusplus::tomlplusplus)

add_library(rodflow_core INTERFACE)
target_link_libraries(rodflow_core INTERFACE rodflow_common rodflow_geometry rodflow_schema rodflow_scene rodflow_io
                      rodflow_analysis rodflow_fit rodflow_report rodflow_campaign rodflow_bench rodflow_run)
