# End-to-end tests of the `mrdfs` command: exit codes, messages, files.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.end_to_end
         COMMAND ${Python3_EXECUTABLE} -m unittest -v cli_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS unit
                     ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>;MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME cli.reproduce
         COMMAND ${Python3_EXECUTABLE} -m unittest -v reproduce_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.reproduce PROPERTIES LABELS unit
                     ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>;MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME cli.sample
         COMMAND ${Python3_EXECUTABLE} -m unittest -v sample_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.sample PROPERTIES LABELS unit ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>")
add_test(NAME cli.memory
         COMMAND ${Python3_EXECUTABLE} -m unittest -v memory_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.memory PROPERTIES LABELS unit ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>")
add_test(NAME cli.survive
         COMMAND ${Python3_EXECUTABLE} -m unittest -v survive_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.survive PROPERTIES LABELS unit ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>")
# mpirun -np 2 and -np 3 against one process: the same report (docs/distributed.md).
if(MRDFS_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.mpi
           COMMAND ${Python3_EXECUTABLE} -m unittest -v mpi_test
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.mpi PROPERTIES LABELS unit
                       ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>;MPIEXEC=${MPIEXEC_EXECUTABLE}")
endif()
add_test(NAME cli.certify
         COMMAND ${Python3_EXECUTABLE} -m unittest -v certify_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.certify PROPERTIES LABELS unit
                     ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>;MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME cli.command_line
         COMMAND ${Python3_EXECUTABLE} -m unittest -v command_line_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.command_line PROPERTIES LABELS unit ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>")
# Issue 25: durations:D, Remark 2 and Section V's linear bound, end to end.
add_test(NAME cli.findings_beyond
         COMMAND ${Python3_EXECUTABLE} -m unittest -v findings_beyond_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.findings_beyond PROPERTIES LABELS unit
                     ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>;MRDFS_SOURCE=${PROJECT_SOURCE_DIR}")
