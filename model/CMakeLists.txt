# The reference semantics of MR-DFS. Pure: no I/O, no threads, no printing.
add_library(mrdfs_model
  src/bounds.cpp
  src/errors.cpp
  src/events.cpp
  src/graph.cpp
  src/optimum.cpp
  src/policy.cpp
  src/rules.cpp
  src/simulate.cpp
  src/step.cpp
  src/successors.cpp
  src/world.cpp
)
add_library(mrdfs::model ALIAS mrdfs_model)
target_include_directories(mrdfs_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrdfs_model PUBLIC Boost::graph)
