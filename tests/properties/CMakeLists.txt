mrdfs_test(properties_claims_tests LABEL unit
  SOURCES claims_test.cpp
  LIBS mrdfs::properties mrdfs::checker mrdfs::model)
