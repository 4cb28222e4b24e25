# Tests of the generators, one binary per ctest label. `generators_tests`
# builds them all. The command test compiles cli/generate_command.cpp itself,
# so that it runs without the rest of the CLI.
set(MRDFS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

mrdfs_test(generators_unit_tests LABEL unit
  SOURCES families_test.cpp graph_io_test.cpp instances_test.cpp generate_command_test.cpp
          ${MRDFS_ROOT}/cli/generate_command.cpp
  LIBS mrdfs::generators CLI11::CLI11)
target_include_directories(generators_unit_tests PRIVATE ${MRDFS_ROOT}/cli)
target_compile_definitions(generators_unit_tests PRIVATE MRDFS_SOURCE_DIR="${MRDFS_ROOT}")

mrdfs_test(generators_exhaustive_tests LABEL exhaustive
  SOURCES rooted_trees_test.cpp rooted_graphs_test.cpp
  LIBS mrdfs::generators)

mrdfs_test(generators_property_tests LABEL property
  SOURCES arbitrary_test.cpp
  LIBS mrdfs::generators_rc rapidcheck_gtest)

mrdfs_test(generators_slow_tests LABEL slow
  SOURCES slow_test.cpp
  LIBS mrdfs::generators)

add_custom_target(generators_tests DEPENDS generators_unit_tests generators_exhaustive_tests
                                           generators_property_tests generators_slow_tests)
