mrdfs_test(html_tests LABEL unit
  SOURCES layout_test.cpp frames_test.cpp page_test.cpp
  LIBS mrdfs::html mrdfs::findings mrdfs::checker mrdfs::model)
target_compile_definitions(html_tests PRIVATE MRDFS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_include_directories(html_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/findings)

# The page in a real browser: Debian's chromium, headless, driven by
# puppeteer-core (tests/html/package.json, installed by scripts/install-deps).
# Skipped, saying why, when node, chromium or node_modules are missing.
find_program(MRDFS_NODE node)
if(MRDFS_NODE)
  add_test(NAME html.browser COMMAND ${MRDFS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs)
else()
  add_test(NAME html.browser COMMAND ${CMAKE_COMMAND} -E echo "SKIP: node is not installed (scripts/install-deps)")
endif()
set_tests_properties(html.browser PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MRDFS=$<TARGET_FILE:mrdfs>")
