# The layout is the architecture (docs/design.md, "The layout"): checked from
# the sources by check_layout.py, so that an include from a lower library to a
# higher one, a cycle of includes, or a domain type defined in cli/ fails.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout.includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py ${PROJECT_SOURCE_DIR} includes)
set_tests_properties(layout.includes PROPERTIES LABELS unit)
add_test(NAME layout.cli_types
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py ${PROJECT_SOURCE_DIR} cli-types)
set_tests_properties(layout.cli_types PROPERTIES LABELS unit)
# ... and that the checks fail where they should, on trees of their own.
add_test(NAME layout.check_layout
         COMMAND ${Python3_EXECUTABLE} -m unittest -v check_layout_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(layout.check_layout PROPERTIES LABELS unit)
