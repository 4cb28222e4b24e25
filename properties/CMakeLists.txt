# The paper's claims, one per file, tabled in registry.cpp.
add_library(mrdfs_properties
  registry.cpp
  mutants.cpp
  mutation_analysis.cpp
  tree_usage.cpp
  lemma1_edge_use.cpp
  lemma2_same_finish.cpp
  theorem1_complete_in_2e.cpp
  remark1_never_worse_than_dfs.cpp
  lower_bound.cpp
  lemma3_subtree.cpp
  lemma3_statement.cpp
  lemma3_proof.cpp
  lemma4_exploration_time.cpp
  theorem2_tree_bound.cpp
  theorem2_excess_multiplicity.cpp
  theorem3_two_robots.cpp
  lemma5_recursion.cpp
  theorem2_strict.cpp
  theorem2_abstract.cpp
  theorem3_competitive.cpp
  remark3_competitive_ratio.cpp
  nary_symmetry.cpp
  execution_equivalence.cpp
  alg1_equals_alg2.cpp
  compact_device.cpp
  tightness.cpp
  readings.cpp
  termination.cpp
  success.cpp
  crash_tolerance.cpp
  erasure_nontermination.cpp
  sync_in_async.cpp
  remark1_work.cpp
  theorem3_work.cpp
  remark2_sharper_multiplicity.cpp
  worst_cases.cpp
  section5_linear_bound.cpp
)
add_library(mrdfs::properties ALIAS mrdfs_properties)
target_include_directories(mrdfs_properties PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_properties PUBLIC mrdfs::certify mrdfs::report mrdfs::checker mrdfs::model PRIVATE fmt::fmt)
mrdfs_install_library(mrdfs_properties properties HEADERS
  mrdfs/properties/registry.hpp
  mrdfs/properties/tightness.hpp
  mrdfs/properties/mutants.hpp
)
