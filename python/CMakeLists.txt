# The Python package `mrdfs` (docs/python.md): pybind11 bindings of the model,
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

# The package mrdfs: the compiled module mrdfs._mrdfs, the __init__.py that
# names its contents, their type stubs (__init__.pyi) and the PEP 561 marker
# py.typed. The build tree holds the package as it is installed
# (build/<preset>/python/mrdfs/), so that PYTHONPATH=build/<preset>/python imports it.
pybind11_add_module(mrdfs_python NO_EXTRAS module.cpp calls.cpp sweeps.cpp python_robots.cpp)
set(MRDFS_PYTHON_PACKAGE_FILES mrdfs/__init__.py mrdfs/__init__.pyi mrdfs/py.typed)
foreach(file IN LISTS MRDFS_PYTHON_PACKAGE_FILES)
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()
set_target_properties(mrdfs_python PROPERTIES OUTPUT_NAME _mrdfs LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mrdfs)
target_compile_definitions(mrdfs_python PRIVATE MRDFS_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrdfs_python PRIVATE mrdfs::properties mrdfs::certify mrdfs::report mrdfs::checker mrdfs::generators mrdfs::model
                      fmt::fmt)
# Keep the static libraries' symbols inside the module, so that another
# extension in the same interpreter linking its own copy does not bind to ours.
target_link_options(mrdfs_python PRIVATE -Wl,--exclude-libs,ALL)

set(MRDFS_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the module mrdfs, under the prefix")
install(TARGETS mrdfs_python LIBRARY DESTINATION ${MRDFS_PYTHON_INSTALL_DIR}/mrdfs COMPONENT python)
install(FILES ${MRDFS_PYTHON_PACKAGE_FILES} DESTINATION ${MRDFS_PYTHON_INSTALL_DIR}/mrdfs COMPONENT python)
