# Fuzz targets (one per reader of outside input). In every build each target's
# LLVMFuzzerTestOneInput runs, through regression_main.cpp, on its seed corpus and on every input
# that once crashed it (ctest fuzz_regressions_<target>). With -DRODFLOW_FUZZ=ON and clang, each
# is also a libFuzzer binary fuzz_<target>; see tests/fuzz/README.md for the build and the runs.
set(fuzz_targets dump scene fit_csv manifest trajectory_bytes trajectory_schema)
set(fuzz_dump_libs rodflow_io)
set(fuzz_scene_libs rodflow_scene)
set(fuzz_fit_csv_libs rodflow_fit)
set(fuzz_manifest_libs rodflow_campaign)
set(fuzz_trajectory_bytes_libs rodflow_schema)
set(fuzz_trajectory_schema_libs rodflow_schema)
foreach(target ${fuzz_targets})
  add_executable(fuzz_regress_${target} fuzz_${target}.cpp regression_main.cpp)
  target_link_libraries(fuzz_regress_${target} PRIVATE ${fuzz_${target}_libs})
  add_test(NAME fuzz_regressions_${target}
           COMMAND fuzz_regress_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}"
                   "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  set_tests_properties(fuzz_regressions_${target} PROPERTIES TIMEOUT 300)
  if(RODFLOW_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "RODFLOW_FUZZ needs clang (CXX=clang++-14): libFuzzer is clang's")
    endif()
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_libs})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
