# Tests of proofs/: the proved results for small parameters (label proof, under
# a minute on 2 cores) and a longer tier for larger ones (label slow).
mrdfs_test(proofs_test LABEL proof
  SOURCES lemma3_test.cpp lemma3_replay_test.cpp synchronised_returns_test.cpp arithmetic_test.cpp
          offline_optimum_test.cpp bounded_model_check_test.cpp linear_bound_test.cpp
  LIBS mrdfs::proofs mrdfs::model)
mrdfs_test(proofs_slow_test LABEL slow
  SOURCES lemma3_slow_test.cpp
  LIBS mrdfs::proofs mrdfs::model)
