mrdfs_test(checker_search_tests LABEL unit
  SOURCES search_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_naive_tests LABEL exhaustive
  SOURCES naive_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_symmetry_tests LABEL exhaustive
  SOURCES symmetry_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_sweep_tests LABEL unit
  SOURCES sweep_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_async_tests LABEL exhaustive
  SOURCES async_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_reductions_tests LABEL exhaustive
  SOURCES reductions_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::properties mrdfs::generators mrdfs::model)
mrdfs_test(checker_distributed_tests LABEL unit
  SOURCES distributed_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::properties mrdfs::generators mrdfs::model fmt::fmt)
mrdfs_test(checker_sweep_settings_tests LABEL unit
  SOURCES sweep_settings_test.cpp
  LIBS mrdfs::checker mrdfs::model)
mrdfs_test(checker_layer_checkpoint_tests LABEL unit
  SOURCES layer_checkpoint_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::generators mrdfs::model fmt::fmt)
# Partial-order reduction against the search without it: the small sweeps in
# the unit tier, the issue's bounds (PartialOrderSlow.*) under `slow`.
add_executable(checker_partial_order_tests partial_order_test.cpp)
target_link_libraries(checker_partial_order_tests PRIVATE mrdfs::checker mrdfs::properties mrdfs::model
                      GTest::gtest_main GTest::gmock)
gtest_discover_tests(checker_partial_order_tests TEST_FILTER "-PartialOrderSlow.*" PROPERTIES LABELS unit
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(checker_partial_order_tests TEST_FILTER "PartialOrderSlow.*" TEST_SUFFIX "_slow"
                     PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
mrdfs_test(checker_sample_tests LABEL unit
  SOURCES sample_test.cpp
  LIBS mrdfs::checker mrdfs::model)
