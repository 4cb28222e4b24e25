# The Python module `mrdfs` (docs/python.md): pybind11 bindings of the model,
# replay, trace certification and in-process live certification, for users'
# pytest suites. Built for Debian's /usr/bin/python3, whose packages
# (python3-pybind11, python3-pytest) scripts/install-deps installs: the first
# python3 on PATH may be another interpreter without them. On by default when
# pybind11 is found, except under AddressSanitizer (a Python process would
# have to preload the sanitizer's runtime to load the module).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module mrdfs is built for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(default OFF)
if(pybind11_FOUND AND NOT MRDFS_ASAN)
  set(default ON)
endif()
option(MRDFS_PYTHON "Build the Python module mrdfs (python/; needs pybind11-dev and python3-dev)" ${default})
if(NOT MRDFS_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "MRDFS_PYTHON is ON but pybind11 was not found for ${Python_EXECUTABLE} "
                      "(Debian: apt-get install pybind11-dev python3-dev, or scripts/install-deps)")
endif()

pybind11_add_module(mrdfs_python NO_EXTRAS module.cpp calls.cpp python_robots.cpp)
set_target_properties(mrdfs_python PROPERTIES OUTPUT_NAME mrdfs)
target_compile_definitions(mrdfs_python PRIVATE MRDFS_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrdfs_python PRIVATE mrdfs::properties mrdfs::checker mrdfs::generators mrdfs::model
                      fmt::fmt)
# Keep the static libraries' symbols inside the module, so that another
# extension in the same interpreter linking its own copy does not bind to ours.
target_link_options(mrdfs_python PRIVATE -Wl,--exclude-libs,ALL)

set(MRDFS_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the module mrdfs, under the prefix")
install(TARGETS mrdfs_python LIBRARY DESTINATION ${MRDFS_PYTHON_INSTALL_DIR} COMPONENT python)
