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
mrdfs_test(checker_sample_tests LABEL unit
  SOURCES sample_test.cpp
  LIBS mrdfs::checker mrdfs::model)
