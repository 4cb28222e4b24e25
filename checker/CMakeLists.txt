# State-space search over the model, traces and replay. Knows no claim by name.
add_library(mrdfs_checker
  src/certify.cpp
  src/execution.cpp
  src/sample.cpp
  src/draw.cpp
  src/live.cpp
  src/trace.cpp
  src/search.cpp
  src/sweep.cpp
  src/report.cpp
  src/report_reader.cpp
  src/checkpoint.cpp
)
add_library(mrdfs::checker ALIAS mrdfs_checker)
target_include_directories(mrdfs_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrdfs_checker PUBLIC mrdfs::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

# The MPI layer of a distributed sweep (distributed.hpp): a library of its own,
# so that mrdfs::checker builds and links without MPI.
if(MRDFS_MPI)
  add_library(mrdfs_checker_mpi src/distributed.cpp)
  add_library(mrdfs::checker_mpi ALIAS mrdfs_checker_mpi)
  target_link_libraries(mrdfs_checker_mpi PUBLIC mrdfs::checker PRIVATE MPI::MPI_CXX fmt::fmt Threads::Threads)
endif()
