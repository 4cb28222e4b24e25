# The Python module mrdfs (python/), with the interpreter it was built for:
# its own tests here, and the pytest file of examples/python, as a user runs it.
set(environment "PYTHONPATH=$<TARGET_FILE_DIR:mrdfs_python>" PYTHONDONTWRITEBYTECODE=1
                "MRDFS=$<TARGET_FILE:mrdfs>" "MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME python.module
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.examples
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/examples/python)
set_tests_properties(python.module python.examples PROPERTIES LABELS unit ENVIRONMENT "${environment}")
