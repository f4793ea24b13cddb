cmake_minimum_required(VERSION 3.22)
project(rodflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RODFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RODFLOW_TESTS "Build the GoogleTest suite" ON)
option(RODFLOW_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see tests/fuzz/README.md)" OFF)
# The DEM engine (minimal_dem/) built for the CPU of the build machine, with fused multiply-add
# (-march=native -ffp-contract=fast): about 10% faster per step. Turn off for binaries that must
# run on other machines (packages). Results stay bit-identical for any thread count and across
# restarts either way (the same binary computes every path); they differ from an OFF build by
# round-off.
option(RODFLOW_NATIVE "Build the DEM engine for this machine's CPU (-march=native, FMA)" ON)

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O2 (GCC bug 105651,
  # fixed in GCC 13); it points into libstdc++, not at our code.
  add_compile_options(-Wno-restrict)
endif()
if(RODFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# HDF5 linked statically (libhdf5.a of Debian's libhdf5-dev) and executables with --as-needed: the
# shared libhdf5 pulls in libcurl and some 25 libraries behind it (TLS, Kerberos, LDAP) for a
# remote-file driver rodflow never uses, and loading them took ~8 ms of every rodflow process's
# start (21 -> 13 ms for `rodflow --version`; every ctest runs it).
set(HDF5_USE_STATIC_LIBRARIES ON)
find_package(HDF5 REQUIRED COMPONENTS C)
string(APPEND CMAKE_EXE_LINKER_FLAGS " -Wl,--as-needed")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
# SHA-256 (common/sha256.cpp) from libcrypto.a: loading the shared libcrypto (5 MB, thousands of
# relocations) for one hash function took ~2 ms of every rodflow process's start.
set(OPENSSL_USE_STATIC_LIBS TRUE)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
# Ceres's chain, GSL, zlib and HDF5's szip from the archives beside their shared libraries
# (cmake/RodflowStaticDeps.cmake): 14 shared libraries loaded instead of 34, `rodflow --version`
# 11.4 -> 9.2 ms; then also libgomp and the runtimes behind those archives (libgfortran,
# libquadmath, libaec), from the compiler's archives where the system has none, and executables
# without PIE (no relative relocations to apply, page by page, at every start): 10 shared
# libraries, 9.2 -> 7.4 ms. Every process, every test.
option(RODFLOW_STATIC_DEPS "link the dependencies that ship a static archive from it" ON)
include(cmake/RodflowStaticDeps.cmake)
if(RODFLOW_STATIC_DEPS)
  rodflow_link_static_deps(TARGETS Ceres::ceres GSL::gsl ZLIB::ZLIB OpenMP::OpenMP_CXX VARIABLES HDF5_LIBRARIES)
  include(CheckPIESupported)
  check_pie_supported()
  set(CMAKE_POSITION_INDEPENDENT_CODE OFF)
  # And the C++ runtime (toml++ compiled in, src/CMakeLists.txt: no C++ shared library left to
  # share it with): 7 shared libraries, 7.4 -> 7.0 ms. Not under the sanitizers, which replace
  # operator new and delete from their own shared runtime.
  if(NOT RODFLOW_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_link_options(-static-libstdc++ -static-libgcc)
  endif()
endif()

include(GNUInstallDirs)
configure_file(cmake/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/rodflow/version.h" @ONLY)
# The binary finds the shipped data at <its dir>/../share/rodflow (src/rodflow/common/data_dir.h):
# P/share/rodflow/datasets once installed; in the build tree, a link to the source datasets, so
# build/tools/rodflow runs the shipped campaigns without a source path compiled in.
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/share/rodflow")
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/datasets" "${CMAKE_CURRENT_BINARY_DIR}/share/rodflow/datasets" SYMBOLIC)

add_subdirectory(src)
add_subdirectory(minimal_dem)
add_subdirectory(tools)
include(cmake/RodflowInstall.cmake)
if(RODFLOW_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/install)
endif()
