# One GoogleTest executable per test file (tests/<module>/test_<name>.cpp), discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE rodflow_core minimal_dem GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE RODFLOW_TEST_DATA="${PROJECT_SOURCE_DIR}/datasets"
                                             RODFLOW_BINARY="$<TARGET_FILE:rodflow>")
  file(READ ${src} test_text)
  if(test_text MATCHES "run_rodflow")  # tests that run the command line need the binary built
    add_dependencies(${name} rodflow)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
add_subdirectory(fuzz)
