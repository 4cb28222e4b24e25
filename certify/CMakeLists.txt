# Judging someone else's implementation against the model: the referee, traces
# (read, written, evaluated, replayed, simulated), trace certification, live
# certification (the protocol, the subprocess with its process group and
# time-outs, the reduction over interleavings) and certificates.
add_library(mrdfs_certify
  src/referee.cpp
  src/trace.cpp
  src/trace_evaluator.cpp
  src/counterexample_trace.cpp
  src/simulation.cpp
  src/live.cpp
  src/live_reduction.cpp
  src/protocol.cpp
  src/subprocess_implementation.cpp
  src/certification.cpp
  src/run_tables.cpp
)
add_library(mrdfs::certify ALIAS mrdfs_certify)
target_include_directories(mrdfs_certify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_certify PUBLIC mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json PRIVATE mrdfs::report fmt::fmt)
# The certificate names the suite (suite_version()).
target_compile_definitions(mrdfs_certify PRIVATE MRDFS_VERSION="${PROJECT_VERSION}")
mrdfs_install_library(mrdfs_certify certify HEADERS
  mrdfs/certify/certification.hpp
  mrdfs/certify/certify.hpp
  mrdfs/certify/counterexample_trace.hpp
  mrdfs/certify/live.hpp
  mrdfs/certify/protocol.hpp
  mrdfs/certify/referee.hpp
  mrdfs/certify/run_tables.hpp
  mrdfs/certify/simulation.hpp
  mrdfs/certify/subprocess_implementation.hpp
  mrdfs/certify/trace.hpp
  mrdfs/certify/trace_evaluator.hpp
)
