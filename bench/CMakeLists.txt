# Google Benchmark programs. Results are written down in docs/performance.md.
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ is not built")
  return()
endif()

function(mrdfs_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark_main)
endfunction()

mrdfs_bench(model_bench SOURCES model_bench.cpp LIBS mrdfs::model mrdfs::generators)
mrdfs_bench(generators_bench SOURCES generators_bench.cpp LIBS mrdfs::generators)
mrdfs_bench(checker_bench SOURCES checker_bench.cpp LIBS mrdfs::checker mrdfs::properties mrdfs::generators)
mrdfs_bench(certify_bench SOURCES certify_bench.cpp LIBS mrdfs::certify mrdfs::checker mrdfs::properties)
