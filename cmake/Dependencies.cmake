# Every dependency comes from a Debian bookworm package (scripts/install-deps).
find_package(PkgConfig REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Z3 ships no CMake config on Debian: use pkg-config behind an alias.
pkg_check_modules(Z3 REQUIRED IMPORTED_TARGET z3)
if(NOT TARGET mrdfs::z3)
  add_library(mrdfs::z3 ALIAS PkgConfig::Z3)
endif()

# zstd (Debian: libzstd-dev) compresses the checkpoints of a layered search.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  find_package(GTest CONFIG REQUIRED)
  find_package(rapidcheck CONFIG REQUIRED)
endif()
find_package(benchmark CONFIG)

# MPI (Debian's OpenMPI: libopenmpi-dev, openmpi-bin) is optional: with it,
# `mpirun -np N mrdfs verify` distributes a sweep over N processes.
find_package(MPI COMPONENTS CXX)
option(MRDFS_MPI "Distribute sweeps over MPI ranks (docs/distributed.md)" ${MPI_CXX_FOUND})
if(MRDFS_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MRDFS_MPI is ON, but CMake's FindMPI found no MPI for C++ (scripts/install-deps installs OpenMPI)")
endif()
