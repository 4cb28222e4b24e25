# libFuzzer targets, one per reader, built only by the fuzz preset (clang-14,
# -fsanitize=fuzzer,address,undefined; docs/reliability.md). Each target's seed
# corpus is corpus/<target>/; ctest replays it with a fixed -runs= count and
# seed (replay.cmake: deterministic, not timed), and scripts/fuzz runs a target
# for a given time. One more target is one more mrdfs_fuzz line. The report
# reader's target belongs with the report reader (branch ops).
if(NOT MRDFS_FUZZ)
  return()
endif()

set(MRDFS_FUZZ_RUNS 2000 CACHE STRING "Executions per fuzz target when ctest replays its corpus")
add_custom_target(fuzz_targets)

# mrdfs_fuzz(NAME [TIMEOUT S] LIBS ...): NAME_fuzz.cpp and the seeds in corpus/NAME/ ->
# the target NAME_fuzz and the test fuzz.NAME; an input that runs longer than S seconds
# (default 10) is a finding. NAME_fuzz.timeout tells scripts/fuzz the same S.
function(mrdfs_fuzz name)
  cmake_parse_arguments(F "" "TIMEOUT" "LIBS" ${ARGN})
  if(NOT F_TIMEOUT)
    set(F_TIMEOUT 10)
  endif()
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    message(FATAL_ERROR "fuzz target ${name}: put its seed inputs in tests/fuzz/corpus/${name}/")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzz.timeout "${F_TIMEOUT}\n")
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name}_fuzz)
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}_fuzz>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -DRUNS=${MRDFS_FUZZ_RUNS} -DTIMEOUT=${F_TIMEOUT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/replay.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()

mrdfs_fuzz(dot LIBS mrdfs::generators)
mrdfs_fuzz(edge_list LIBS mrdfs::generators)
mrdfs_fuzz(graph6 LIBS mrdfs::generators)
# The instance language builds up to 10^6 parameter tuples for wide ranges
# (path:n=1..928201: 0.2 s in the release build, 12 s under the sanitizers).
mrdfs_fuzz(instances TIMEOUT 30 LIBS mrdfs::generators)
mrdfs_fuzz(trace LIBS mrdfs::certify mrdfs::checker mrdfs::properties)
mrdfs_fuzz(protocol LIBS mrdfs::certify mrdfs::checker)
mrdfs_fuzz(report_reader LIBS mrdfs::report mrdfs::checker)
