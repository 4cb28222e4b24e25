mrdfs_test(model_tests LABEL unit
  SOURCES graph_test.cpp rules_test.cpp step_test.cpp runs_test.cpp bounds_test.cpp policy_test.cpp mutation_test.cpp
          durations_test.cpp
  LIBS mrdfs::model)
mrdfs_test(model_successor_tests LABEL exhaustive
  SOURCES successors_test.cpp
  LIBS mrdfs::model)
mrdfs_test(model_property_tests LABEL property
  SOURCES policy_property_test.cpp
  LIBS mrdfs::model rapidcheck rapidcheck_gtest)
mrdfs_test(model_optimum_tests LABEL unit
  SOURCES optimum_test.cpp
  LIBS mrdfs::model)
