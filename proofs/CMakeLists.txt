# Z3 encodings of the paper's claims, one claim per file (docs/proofs.md).
# Depends on the model only (STYLE.md: proofs -> model).
add_library(mrdfs_proofs
  src/verdict.cpp
  src/polynomials.cpp
  src/lemma3_decreasing_branching.cpp
  src/lemma3_sequence_encoding.cpp
  src/lemma3_replay.cpp
  src/lemma5_recursion.cpp
  src/lemma5_binomial_sum.cpp
  src/theorem2_strict.cpp
  src/theorem2_abstract.cpp
  src/theorem3_arithmetic.cpp
  src/offline_optimum.cpp
  src/bounded_model_check.cpp
  src/section5_linear_bound.cpp
  src/claims.cpp
  src/stop_signals.cpp
  src/prove_run.cpp
)
add_library(mrdfs::proofs ALIAS mrdfs_proofs)
target_include_directories(mrdfs_proofs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrdfs_proofs PUBLIC mrdfs::model mrdfs::z3 nlohmann_json::nlohmann_json PRIVATE fmt::fmt Threads::Threads)
