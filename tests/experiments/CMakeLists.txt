mrdfs_test(experiments_section5_tests LABEL unit
  SOURCES section5_test.cpp
  LIBS mrdfs::experiments mrdfs::model)
mrdfs_test(experiments_reproduce_tests LABEL unit
  SOURCES reproduce_test.cpp
  LIBS mrdfs::experiments mrdfs::model fmt::fmt)
