# The state-space search over the model and its reductions, sweeps, sampling,
# checkpoints and the distributed exchange. Knows no claim by name, no trace
# and no report format (certify/ and report/ build on it).
add_library(mrdfs_checker
  src/execution.cpp
  src/sample.cpp
  src/draw.cpp
  src/search.cpp
  src/exchange.cpp
  src/untimed_search.cpp
  src/engine.cpp
  src/state.cpp
  src/canonical.cpp
  src/automorphisms.cpp
  src/count.cpp
  src/pool.cpp
  src/sweep.cpp
  src/sweep_settings.cpp
  src/estimate.cpp
  src/checkpoint.cpp
  src/layer_checkpoint.cpp
  src/long_run.cpp
)
add_library(mrdfs::checker ALIAS mrdfs_checker)
target_include_directories(mrdfs_checker PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_checker PUBLIC mrdfs::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
# sweep.cpp and sample.cpp run worker threads.
target_link_libraries(mrdfs_checker PRIVATE Threads::Threads)
# layer_checkpoint.cpp compresses the snapshots of a layered search.
target_link_libraries(mrdfs_checker PRIVATE PkgConfig::ZSTD)
mrdfs_install_library(mrdfs_checker checker HEADERS
  mrdfs/checker/checkpoint.hpp
  mrdfs/checker/count.hpp
  mrdfs/checker/draw.hpp
  mrdfs/checker/estimate.hpp
  mrdfs/checker/execution.hpp
  mrdfs/checker/layer_checkpoint.hpp
  mrdfs/checker/long_run.hpp
  mrdfs/checker/property.hpp
  mrdfs/checker/sample.hpp
  mrdfs/checker/search.hpp
  mrdfs/checker/sweep.hpp
  mrdfs/checker/sweep_settings.hpp
)

# The MPI layer of a distributed sweep (distributed.hpp): a library of its own,
# so that mrdfs::checker builds and links without MPI.
if(MRDFS_MPI)
  add_library(mrdfs_checker_mpi src/distributed.cpp)
  add_library(mrdfs::checker_mpi ALIAS mrdfs_checker_mpi)
  target_link_libraries(mrdfs_checker_mpi PUBLIC mrdfs::checker PRIVATE MPI::MPI_CXX fmt::fmt Threads::Threads)
endif()
