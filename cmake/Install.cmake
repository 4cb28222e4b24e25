# `cmake --install` for users' own CMake projects (docs/library.md): the
# public headers, the static libraries of model/, generators/, checker/,
# certify/, report/, properties/, findings/ and html/, and a package config, so that a project can
#     find_package(mrdfs CONFIG REQUIRED)
#     target_link_libraries(my_robots PRIVATE mrdfs::checker mrdfs::generators)
# with the same target names as in this build tree. Components: development
# (libraries, headers, package config), runtime (the mrdfs command), python
# (the module mrdfs, python/). Each library's own CMakeLists.txt calls
# mrdfs_install_library(); the export set is written at generate time, so it
# may be declared before the libraries join it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MRDFS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrdfs)

# mrdfs_install_library(TARGET NAME HEADERS h...): installs TARGET as mrdfs::NAME
# and the headers listed, paths under the include/ folder beside the calling
# CMakeLists.txt: the library's public API (docs/library.md lists them, with
# their entry points; install.header_list checks that it lists exactly these).
# A header not listed (pool.hpp, exchange.hpp: forward-declared where the API
# names them) is not installed. C++20 is a usage requirement: a project that
# sets no standard compiles the headers (install.consumer). Position-
# independent code, so that the static library also links into shared
# objects: the Python module (python/), a user's ROS node or plugin.
function(mrdfs_install_library target name)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "" "HEADERS")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_20)
  install(TARGETS ${target} EXPORT mrdfsTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  foreach(header IN LISTS ARG_HEADERS)
    set(file ${CMAKE_CURRENT_SOURCE_DIR}/include/${header})
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "mrdfs_install_library(${target}): no header ${file}")
    endif()
    get_filename_component(folder ${header} DIRECTORY)
    install(FILES ${file} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder} COMPONENT development)
  endforeach()
endfunction()

install(EXPORT mrdfsTargets NAMESPACE mrdfs:: DESTINATION ${MRDFS_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrdfsConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/mrdfsConfig.cmake
                              INSTALL_DESTINATION ${MRDFS_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the interface, so only the same minor matches.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mrdfsConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mrdfsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mrdfsConfigVersion.cmake
        DESTINATION ${MRDFS_INSTALL_CMAKEDIR} COMPONENT development)

# The build tree as a package too (mrdfs_DIR=build/release), for trying a
# project against a build without installing it.
export(EXPORT mrdfsTargets NAMESPACE mrdfs:: FILE ${CMAKE_CURRENT_BINARY_DIR}/mrdfsTargets.cmake)
