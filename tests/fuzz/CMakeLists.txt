# libFuzzer targets, one per reader, built only by the fuzz preset (clang-14,
# -fsanitize=fuzzer,address,undefined; docs/reliability.md). Each target's seed
# corpus is corpus/<target>/; ctest replays it with a fixed -runs= count and
# seed (replay.cmake: deterministic, not timed), and scripts/fuzz runs a target
# for a given time. One more target is one more mrdfs_fuzz line. The report
# reader's target belongs with the report reader (branch ops).
if(NOT MRDFS_FUZZ)
  return()
endif()

set(MRDFS_FUZZ_RUNS 20000 CACHE STRING "Executions per fuzz target when ctest replays its corpus")
add_custom_target(fuzz_targets)

# mrdfs_fuzz(NAME LIBS ...): NAME_fuzz.cpp -> the target NAME_fuzz and the test fuzz.NAME.
function(mrdfs_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name}_fuzz)
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}_fuzz>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -DRUNS=${MRDFS_FUZZ_RUNS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/replay.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()

mrdfs_fuzz(dot LIBS mrdfs::generators)
mrdfs_fuzz(edge_list LIBS mrdfs::generators)
mrdfs_fuzz(graph6 LIBS mrdfs::generators)
mrdfs_fuzz(instances LIBS mrdfs::generators)
mrdfs_fuzz(trace LIBS mrdfs::checker mrdfs::properties)
mrdfs_fuzz(protocol LIBS mrdfs::checker)
