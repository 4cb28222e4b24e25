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
target_include_directories(mrdfs_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_model PUBLIC Boost::graph)
# A user's code compiles the model's inline functions too: give it the guard
# against g++ 12's SLP miscompilation that this build uses (docs/design.md,
# "Compiler"). The build tree has it already, in every target's flags.
target_compile_options(mrdfs_model INTERFACE $<INSTALL_INTERFACE:$<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>>)
mrdfs_install_library(mrdfs_model model HEADERS
  mrdfs/model/bounds.hpp
  mrdfs/model/errors.hpp
  mrdfs/model/events.hpp
  mrdfs/model/graph.hpp
  mrdfs/model/optimum.hpp
  mrdfs/model/policy.hpp
  mrdfs/model/rules.hpp
  mrdfs/model/simulate.hpp
  mrdfs/model/step.hpp
  mrdfs/model/successors.hpp
  mrdfs/model/uint128.hpp
  mrdfs/model/world.hpp
)
