mrdfs_test(certify_live_tests LABEL unit
  SOURCES live_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::model fmt::fmt)
mrdfs_test(certify_tests LABEL unit
  SOURCES certify_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(certify_memory_tests LABEL unit
  SOURCES certify_memory_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::model)
mrdfs_test(certify_trace_v2_tests LABEL unit
  SOURCES trace_v2_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(certify_live_orders_tests LABEL exhaustive
  SOURCES live_orders_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::generators mrdfs::model)
mrdfs_test(certify_live_orders_slow_tests LABEL slow
  SOURCES live_orders_slow_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::generators mrdfs::model)
mrdfs_test(certify_sampled_counterexample_tests LABEL unit
  SOURCES sampled_counterexample_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(certify_run_tables_tests LABEL unit
  SOURCES run_tables_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json)
mrdfs_test(certify_trace_batch_tests LABEL unit
  SOURCES trace_batch_test.cpp
  LIBS mrdfs::certify mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json)
