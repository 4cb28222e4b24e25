# Tests mirror the source folders. Labels: unit, property, exhaustive, proof, slow.
include(GoogleTest)

# mrdfs_test(NAME LABEL label SOURCES ... LIBS ...)
function(mrdfs_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(part compiler layout model generators checker certify report properties proofs cli fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The libraries behind the commands: the Section V experiments, the findings page, the HTML report.
foreach(part experiments findings html)
  add_subdirectory(${part})
endforeach()
# The installed package (cmake/Install.cmake) and the Python module (python/).
add_subdirectory(install)
if(TARGET mrdfs_python)
  add_subdirectory(python)
endif()
