mrdfs_test(properties_claims_tests LABEL unit
  SOURCES claims_test.cpp
  LIBS mrdfs::properties mrdfs::checker mrdfs::model)
mrdfs_test(properties_doc_tests LABEL unit
  SOURCES claims_doc_test.cpp
  LIBS mrdfs::properties)
target_compile_definitions(properties_doc_tests PRIVATE MRDFS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
