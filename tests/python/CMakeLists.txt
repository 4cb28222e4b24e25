# The Python module mrdfs (python/), with the interpreter it was built for:
# its own tests here, and the pytest file of examples/python, as a user runs it.
set(environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1
                "MRDFS=$<TARGET_FILE:mrdfs>" "MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME python.module
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.examples
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/examples/python)
set_tests_properties(python.module python.examples PROPERTIES LABELS unit ENVIRONMENT "${environment}")

# `pip install .` (docs/python.md) into a fresh root: python.pip_install packages the
# module this build made; python.pip_install_build (slow: a build of its own, minutes
# on two cores) lets setup.py build it with CMake from a copy of the checkout.
add_test(NAME python.pip_install
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/pip_install $<TARGET_FILE:mrdfs_python>)
add_test(NAME python.pip_install_build
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/pip_install_build)
set_tests_properties(python.pip_install PROPERTIES LABELS unit TIMEOUT 300)
set_tests_properties(python.pip_install_build PROPERTIES LABELS slow TIMEOUT 3600)
