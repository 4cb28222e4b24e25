# Instances: exhaustive enumerators (trees by level sequences, graphs by nauty),
# families, random instances, graph files, and the instance language.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NAUTY REQUIRED IMPORTED_TARGET nauty)

add_library(mrdfs_generators
  src/random.cpp
  src/port_conventions.cpp
  src/rooted_trees.cpp
  src/connected_graphs.cpp
  src/automorphism_orbits.cpp
  src/rooted_graphs.cpp
  src/families.cpp
  src/random_families.cpp
  src/graph6.cpp
  src/dot.cpp
  src/edge_list.cpp
  src/graph_file.cpp
  src/spec_syntax.cpp
  src/family_table.cpp
  src/instance_streams.cpp
  src/instances.cpp
  src/feeds.cpp
  src/instance_language_help.cpp
)
add_library(mrdfs::generators ALIAS mrdfs_generators)
target_include_directories(mrdfs_generators PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# checker/: the sweeps' feed (feeds.hpp) carries checker::SweepInstance.
target_link_libraries(mrdfs_generators PUBLIC mrdfs::checker mrdfs::model PRIVATE PkgConfig::NAUTY)
mrdfs_install_library(mrdfs_generators generators HEADERS
  mrdfs/generators/automorphisms.hpp
  mrdfs/generators/connected_graphs.hpp
  mrdfs/generators/families.hpp
  mrdfs/generators/feeds.hpp
  mrdfs/generators/graph_io.hpp
  mrdfs/generators/instances.hpp
  mrdfs/generators/limits.hpp
  mrdfs/generators/port_conventions.hpp
  mrdfs/generators/random.hpp
  mrdfs/generators/rooted_graphs.hpp
  mrdfs/generators/rooted_trees.hpp
)

# RapidCheck generators of rooted trees and graphs, header-only, kept apart so
# that the main library does not depend on RapidCheck.
if(TARGET rapidcheck)
  add_library(mrdfs_generators_rc INTERFACE)
  add_library(mrdfs::generators_rc ALIAS mrdfs_generators_rc)
  target_include_directories(mrdfs_generators_rc INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/rc/include)
  target_link_libraries(mrdfs_generators_rc INTERFACE mrdfs::generators rapidcheck)
endif()
