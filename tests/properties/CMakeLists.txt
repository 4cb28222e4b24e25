mrdfs_test(properties_claims_tests LABEL unit
  SOURCES claims_test.cpp mutants_test.cpp remark2_test.cpp durations_claims_test.cpp
  LIBS mrdfs::properties mrdfs::checker mrdfs::model)
# The tests build claims from the private shapes of properties/ (broken counterparts).
target_include_directories(properties_claims_tests PRIVATE ${PROJECT_SOURCE_DIR}/properties)
mrdfs_test(properties_doc_tests LABEL unit
  SOURCES claims_doc_test.cpp
  LIBS mrdfs::properties)
target_compile_definitions(properties_doc_tests PRIVATE MRDFS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# Every claim on random runs of large random instances (RapidCheck,
# rc_claims_test.cpp). One binary, two tiers set by RC_PARAMS: label property
# (each test 100 cases, sizes up to 100) and label slow (5000 cases, trees up
# to 300 edges); docs/sampling.md.
if(TARGET mrdfs::generators_rc)
  add_executable(properties_rc_tests rc_claims_test.cpp)
  target_link_libraries(properties_rc_tests PRIVATE mrdfs::properties mrdfs::checker mrdfs::generators_rc
                        mrdfs::model rapidcheck_gtest GTest::gtest_main)
  gtest_discover_tests(properties_rc_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS property ENVIRONMENT "RC_PARAMS=max_success=100 max_size=100")
  add_test(NAME properties_rc_tests.slow COMMAND properties_rc_tests)
  set_tests_properties(properties_rc_tests.slow PROPERTIES LABELS slow
                       ENVIRONMENT "RC_PARAMS=max_success=5000 max_size=300")
endif()
