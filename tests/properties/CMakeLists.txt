mrdfs_test(properties_claims_tests LABEL unit
  SOURCES claims_test.cpp
  LIBS mrdfs::properties mrdfs::checker mrdfs::model)
# The tests build claims from the private shapes of properties/ (broken counterparts).
target_include_directories(properties_claims_tests PRIVATE ${PROJECT_SOURCE_DIR}/properties)
mrdfs_test(properties_doc_tests LABEL unit
  SOURCES claims_doc_test.cpp
  LIBS mrdfs::properties)
target_compile_definitions(properties_doc_tests PRIVATE MRDFS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
