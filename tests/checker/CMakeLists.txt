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
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_live_tests LABEL unit
  SOURCES live_test.cpp
  LIBS mrdfs::checker mrdfs::model fmt::fmt)
mrdfs_test(checker_async_tests LABEL exhaustive
  SOURCES async_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_reductions_tests LABEL exhaustive
  SOURCES reductions_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::generators mrdfs::model)
mrdfs_test(checker_report_reader_tests LABEL unit
  SOURCES report_reader_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_certify_tests LABEL unit
  SOURCES certify_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_certify_memory_tests LABEL unit
  SOURCES certify_memory_test.cpp
  LIBS mrdfs::checker mrdfs::model)
mrdfs_test(checker_distributed_tests LABEL unit
  SOURCES distributed_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::generators mrdfs::model fmt::fmt)
mrdfs_test(checker_trace_v2_tests LABEL unit
  SOURCES trace_v2_test.cpp
  LIBS mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(checker_live_orders_tests LABEL exhaustive
  SOURCES live_orders_test.cpp
  LIBS mrdfs::checker mrdfs::generators mrdfs::model)
mrdfs_test(checker_live_orders_slow_tests LABEL slow
  SOURCES live_orders_slow_test.cpp
  LIBS mrdfs::checker mrdfs::generators mrdfs::model)
