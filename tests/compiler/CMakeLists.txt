# The compiler guard: Debian's g++ 12.2 at -O2/-O3 miscompiles a sum of uint8_t
# comparisons under the SLP vectorizer. This test is always built optimized,
# with the project's release flags (which include -fno-tree-slp-vectorize),
# whatever the build type, and fails if the pattern computes the wrong value.
add_executable(compiler_guard_test slp_sum_guard.cpp)
target_compile_options(compiler_guard_test PRIVATE -O2)
target_link_libraries(compiler_guard_test PRIVATE GTest::gtest_main)
gtest_discover_tests(compiler_guard_test PROPERTIES LABELS unit)
