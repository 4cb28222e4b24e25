# A project of a user's own that sets no C++ standard: the installed targets
# carry C++20 as a usage requirement (their headers use std::span). It links
# every installed library, the report pages' (mrdfs::html, mrdfs::findings)
# included, and is built and run by the test install.consumer.
cmake_minimum_required(VERSION 3.25)
project(mrdfs_consumer LANGUAGES CXX)

find_package(mrdfs 0.1 CONFIG REQUIRED)

add_executable(consumer consumer.cpp)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
target_link_libraries(consumer PRIVATE mrdfs::html mrdfs::findings mrdfs::properties mrdfs::certify mrdfs::report mrdfs::checker
                      mrdfs::generators mrdfs::model)
