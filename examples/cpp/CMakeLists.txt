# An example of a project of one's own that links mrdfs-verify's installed
# libraries (docs/library.md) and certifies its own MR-DFS robots in-process:
#
#   cmake --install build/release --prefix /opt/mrdfs
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=/opt/mrdfs
#   cmake --build build/example && build/example/certify_my_robots
cmake_minimum_required(VERSION 3.25)
project(mrdfs_example_cpp LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(mrdfs 0.1 CONFIG REQUIRED)

add_executable(certify_my_robots certify_my_robots.cpp spreading_robots.cpp)
target_compile_options(certify_my_robots PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
target_link_libraries(certify_my_robots PRIVATE mrdfs::certify mrdfs::checker mrdfs::generators)
