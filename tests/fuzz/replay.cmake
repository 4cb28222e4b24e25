# Replays one fuzz target's corpus for ctest, deterministically: the corpus,
# then RUNS executions in all with the fixed seed 1 (libFuzzer's -runs=), in a
# fresh work directory so that the corpus in the source tree is never written
# and no earlier run's findings change this one.
#   cmake -DFUZZER=path -DCORPUS=dir -DWORK=dir -DRUNS=n -DTIMEOUT=s -P replay.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/new ${WORK}/artifacts)
execute_process(COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -timeout=${TIMEOUT} -rss_limit_mb=2048 -print_final_stats=1
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/new ${CORPUS}
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER}: exit status ${result}; the input that failed is in ${WORK}/artifacts")
endif()
