# The installed package (cmake/Install.cmake) as a user's project sees it: the
# development component is installed into a fresh prefix in this build tree,
# then examples/cpp and a consumer that sets no C++ standard are configured,
# built and run against that prefix alone, every installed header is compiled
# against it, and the headers installed are those docs/library.md lists.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(project_arguments -DPREFIX=${prefix} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                      -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
if(MRDFS_ASAN)
  # The installed libraries were built with the sanitizers: the example must link their runtime.
  list(APPEND project_arguments "-DFLAGS=-fsanitize=address,undefined")
endif()

add_test(NAME install.prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(install.prefix PROPERTIES LABELS unit FIXTURES_SETUP mrdfs_prefix)

# The example certifies its robots on every rooted tree up to 8 edges, k = 1..2,
# under every announcement order; the counts are the model's (485 trees).
add_test(NAME install.example_cpp
         COMMAND ${CMAKE_COMMAND} ${project_arguments} -DSOURCE=${PROJECT_SOURCE_DIR}/examples/cpp
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/example_cpp -DRUN=certify_my_robots
                 "-DEXPECT=conforms on 970 instance x k checks \\([0-9]+ runs, .*\\); every announcement order tried"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_project.cmake)
set_tests_properties(install.example_cpp PROPERTIES LABELS unit FIXTURES_REQUIRED mrdfs_prefix)

# A project that sets no C++ standard links every installed library (the
# report pages' too) and runs: a sweep, its JSON report, its HTML page.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} ${project_arguments} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer -DRUN=consumer
                 "-DEXPECT=consumer: lemma3-statement fails on trees:e=2,index=1, its trace 5 step lines; the page animates it"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_project.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS unit FIXTURES_REQUIRED mrdfs_prefix)

# The installed headers are exactly those docs/library.md lists.
add_test(NAME install.header_list
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DDOC=${PROJECT_SOURCE_DIR}/docs/library.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/header_list.cmake)
set_tests_properties(install.header_list PROPERTIES LABELS unit FIXTURES_REQUIRED mrdfs_prefix)

# Every installed header in one translation unit (seconds), and each alone
# (a minute of Boost.Graph templates, hence slow).
add_test(NAME install.headers
         COMMAND ${CMAKE_COMMAND} ${project_arguments} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/headers
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/headers -DTARGET=all_headers
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_project.cmake)
set_tests_properties(install.headers PROPERTIES LABELS unit FIXTURES_REQUIRED mrdfs_prefix)
add_test(NAME install.headers_alone
         COMMAND ${CMAKE_COMMAND} ${project_arguments} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/headers
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/headers_alone -DTARGET=each_header
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_project.cmake)
set_tests_properties(install.headers_alone PROPERTIES LABELS slow FIXTURES_REQUIRED mrdfs_prefix)
