# minimal_dem: the reference DEM engine (depends on geometry and schema only).
file(GLOB dem_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(dem_sources)
  add_library(minimal_dem STATIC ${dem_sources})
  target_include_directories(minimal_dem PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>"
                             "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(minimal_dem PUBLIC rodflow_geometry rodflow_scene rodflow_schema OpenMP::OpenMP_CXX rodflow_toml)
  if(RODFLOW_NATIVE)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag("-march=native" RODFLOW_HAS_MARCH_NATIVE)
    if(RODFLOW_HAS_MARCH_NATIVE)
      target_compile_options(minimal_dem PRIVATE -march=native -ffp-contract=fast)
    endif()
  endif()
else()
  add_library(minimal_dem INTERFACE)
  target_link_libraries(minimal_dem INTERFACE rodflow_geometry rodflow_scene rodflow_schema)
endif()

# --- install (docs/install.md): the engine library as rodflow::minimal_dem and its headers.
install(TARGETS minimal_dem EXPORT rodflowTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
file(GLOB dem_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
install(FILES ${dem_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minimal_dem)
