# A separate project that uses the installed rodflow package (tests/install): find_package and
# rodflow::core, as a user's analysis code would.
cmake_minimum_required(VERSION 3.22)
project(rodflow_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rodflow REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rodflow::core)
