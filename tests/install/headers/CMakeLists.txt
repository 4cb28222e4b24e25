# Every installed header of mrdfs compiles against the installed prefix alone,
# with the project's warnings as errors: no header needs a private header of
# the source tree (and, with each_header, another header included before it).
cmake_minimum_required(VERSION 3.25)
project(mrdfs_installed_headers LANGUAGES CXX)
# No C++ standard is set here: the targets' usage requirement gives C++20.
# The installed headers are what is checked: do not treat them as system headers.
set(CMAKE_NO_SYSTEM_FROM_IMPORTED ON)

find_package(mrdfs CONFIG REQUIRED)
get_target_property(include_dirs mrdfs::model INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/mrdfs/*.hpp)
list(LENGTH headers count)
if(count EQUAL 0)
  message(FATAL_ERROR "no header installed under ${include_dir}/mrdfs")
endif()
message(STATUS "${count} installed headers under ${include_dir}")

# all_headers: one translation unit includes every installed header, twice
# (the second round checks the include guards): nothing outside the prefix is
# needed. each_header (built only when asked, by the slow test): one
# translation unit per header, so that none relies on another included before
# it. Boost.Graph's templates cost seconds per unit, hence the split.
set(together ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
set(text "")
foreach(header IN LISTS headers)
  string(APPEND text "#include <${header}>\n")
endforeach()
file(WRITE ${together} "${text}${text}")
add_library(all_headers OBJECT ${together})

set(sources)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "#include <${header}>\n#include <${header}>\n")
  list(APPEND sources ${source})
endforeach()
add_library(each_header OBJECT EXCLUDE_FROM_ALL ${sources})

foreach(target all_headers each_header)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
  target_link_libraries(${target} PRIVATE mrdfs::html mrdfs::findings mrdfs::properties mrdfs::checker
                        mrdfs::generators mrdfs::model)
endforeach()
