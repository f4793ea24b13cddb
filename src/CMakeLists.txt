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
  target_include_directories(rodflow_${name} ${scope} "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
                             "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(rodflow_${name} ${scope} ${M_DEPS})
  set_target_properties(rodflow_${name} PROPERTIES EXPORT_NAME ${name})  # rodflow::<name> once installed
  set_property(GLOBAL APPEND PROPERTY RODFLOW_MODULES rodflow_${name})  # installed by the rules below
endfunction()

rodflow_module(common DEPS nlohmann_json::nlohmann_json OpenSSL::Crypto ZLIB::ZLIB)
# common/hdf5_io: the typed HDF5 layer under every file format.
target_include_directories(rodflow_common PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(rodflow_common PUBLIC ${HDF5_LIBRARIES})
# libdeflate (optional, libdeflate-dev): compresses the trajectory's rows several times faster than
# zlib at the same level (common/hdf5_chunk.cpp); without it zlib's compress2, as HDF5 does.
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h)
find_library(LIBDEFLATE_LIBRARY deflate)
if(RODFLOW_STATIC_DEPS AND LIBDEFLATE_LIBRARY)
  rodflow_link_static_deps(VARIABLES LIBDEFLATE_LIBRARY)
endif()
if(LIBDEFLATE_INCLUDE_DIR AND LIBDEFLATE_LIBRARY)
  target_compile_definitions(rodflow_common PRIVATE RODFLOW_HAVE_LIBDEFLATE=1)
  target_include_directories(rodflow_common PRIVATE ${LIBDEFLATE_INCLUDE_DIR})
  target_link_libraries(rodflow_common PUBLIC ${LIBDEFLATE_LIBRARY})
  message(STATUS "rodflow: trajectory compression with libdeflate (${LIBDEFLATE_LIBRARY})")
else()
  message(STATUS "rodflow: libdeflate not found: trajectory compression with zlib")
endif()
# toml: toml++'s implementation compiled once (rodflow/toml/toml_implementation.cpp) from the
# distribution's headers, instead of its shared library.
rodflow_module(toml)
target_compile_definitions(rodflow_toml PUBLIC TOML_HEADER_ONLY=0)
get_target_property(RODFLOW_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
if(RODFLOW_TOML_INCLUDE)
  target_include_directories(rodflow_toml SYSTEM PUBLIC ${RODFLOW_TOML_INCLUDE})
endif()
rodflow_module(geometry DEPS rodflow_common)
rodflow_module(schema DEPS rodflow_geometry Eigen3::Eigen)
# physics: the contact law's damping and contact time (used by scene validation and minimal_dem).
rodflow_module(physics DEPS rodflow_common)
rodflow_module(scene DEPS rodflow_geometry rodflow_physics rodflow_toml)
rodflow_module(io DEPS rodflow_schema rodflow_scene ZLIB::ZLIB rodflow_toml)
# The dump row parser computes scaled coordinates as lo + (hi - lo) xs, rounded twice as written:
# its vector path is compiled for CPUs with FMA (a target attribute), the portable one is not, and
# a fused multiply-add there would make the two differ in the last bit.
set_source_files_properties(rodflow/io/dump_rows.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# stats: numerics shared by analysis and fit (line through the origin, bootstrap).
rodflow_module(stats)
rodflow_module(analysis DEPS rodflow_schema rodflow_stats GSL::gsl Eigen3::Eigen)
rodflow_module(fit DEPS rodflow_common rodflow_schema rodflow_analysis rodflow_stats GSL::gsl Ceres::ceres Eigen3::Eigen
               rodflow_toml)
rodflow_module(report DEPS rodflow_common rodflow_analysis rodflow_fit nlohmann_json::nlohmann_json)
# bench: the benchmarks behind `rodflow bench` (speed, accuracy, stability, the LIGGGHTS cross-check).
rodflow_module(bench DEPS rodflow_analysis rodflow_fit rodflow_report rodflow_io rodflow_scene rodflow_schema minimal_dem
               OpenMP::OpenMP_CXX)
# run: one minimal_dem run streamed to its trajectory (`rodflow simulate`).
rodflow_module(run DEPS rodflow_common rodflow_schema rodflow_scene minimal_dem)
# export: trajectories for viewers and other codes (XDMF for ParaView, GSD, LAMMPS dump; docs/export.md).
rodflow_module(export DEPS rodflow_common rodflow_schema rodflow_analysis nlohmann_json::nlohmann_json)
rodflow_module(campaign DEPS rodflow_common rodflow_geometry rodflow_schema rodflow_scene rodflow_io rodflow_report rodflow_toml)
rodflow_module(pipeline DEPS rodflow_io rodflow_analysis)

add_library(rodflow_core INTERFACE)
target_link_libraries(rodflow_core INTERFACE rodflow_common rodflow_toml rodflow_geometry rodflow_physics rodflow_schema rodflow_scene rodflow_io rodflow_stats
                      rodflow_analysis rodflow_fit rodflow_report rodflow_campaign rodflow_pipeline rodflow_bench rodflow_run rodflow_export)

# --- install (docs/install.md): every module library and its headers, rodflow_core as rodflow::core.
add_library(rodflow::core ALIAS rodflow_core)
set_target_properties(rodflow_core PROPERTIES EXPORT_NAME core)
get_property(rodflow_modules GLOBAL PROPERTY RODFLOW_MODULES)
install(TARGETS ${rodflow_modules} rodflow_core EXPORT rodflowTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY rodflow/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rodflow FILES_MATCHING PATTERN "*.h")
install(FILES "${PROJECT_BINARY_DIR}/generated/rodflow/version.h" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rodflow)
