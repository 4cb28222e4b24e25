mrdfs_test(report_reader_tests LABEL unit
  SOURCES report_reader_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::properties mrdfs::model)
mrdfs_test(report_baseline_tests LABEL unit
  SOURCES baseline_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::model)
mrdfs_test(report_sample_tests LABEL unit
  SOURCES sample_report_test.cpp
  LIBS mrdfs::report mrdfs::checker mrdfs::model)
