mrdfs_test(findings_tests LABEL unit
  SOURCES reports_test.cpp counterexample_test.cpp page_test.cpp
  LIBS mrdfs::findings mrdfs::checker mrdfs::model)
target_compile_definitions(findings_tests PRIVATE MRDFS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
