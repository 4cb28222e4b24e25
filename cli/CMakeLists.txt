# The `mrdfs` command.
add_executable(mrdfs
  main.cpp
  verify_command.cpp
  sample_command.cpp
  claims_command.cpp
  findings_command.cpp
  prove_command.cpp
  linear_bound_command.cpp
  options.cpp
  simulate_command.cpp
  replay_command.cpp
  generate_command.cpp
  certify_command.cpp
  mutants_command.cpp
  reproduce_command.cpp
  report_command.cpp
  merge_command.cpp
  sweep_runner.cpp
)
target_compile_definitions(mrdfs PRIVATE MRDFS_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrdfs PRIVATE mrdfs::properties mrdfs::proofs mrdfs::certify mrdfs::report mrdfs::checker mrdfs::generators mrdfs::model
                      CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
# The commands' logic: the Section V experiments, the findings page, the HTML report.
target_link_libraries(mrdfs PRIVATE mrdfs::experiments mrdfs::findings mrdfs::html)
install(TARGETS mrdfs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# With MPI (MRDFS_MPI), `mpirun -np N mrdfs verify` distributes a sweep's instances (docs/distributed.md).
if(MRDFS_MPI)
  target_link_libraries(mrdfs PRIVATE mrdfs::checker_mpi)
  target_compile_definitions(mrdfs PRIVATE MRDFS_HAVE_MPI=1)
endif()
