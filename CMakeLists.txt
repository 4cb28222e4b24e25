cmake_minimum_required(VERSION 3.25)
project(mrdfs-verify VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's g++ 12.2 miscompiles sums of uint8_t comparisons under the SLP
# vectorizer at -O2/-O3 (see docs/design.md, "Compiler"). Every optimized
# build of a verifier must avoid it; tests/compiler_guard checks the flag works.
set(MRDFS_SAFE_OPT_FLAGS -fno-tree-slp-vectorize)
# -Wno-stringop-overread: GCC 12 warns falsely inside libstdc++'s vector<uint8_t>
# comparison (memcmp bound), which the tests use on worlds.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -Wno-stringop-overread ${MRDFS_SAFE_OPT_FLAGS})

option(MRDFS_WERROR "Treat warnings as errors" OFF)
if(MRDFS_WERROR)
  add_compile_options(-Werror)
endif()

option(MRDFS_ASAN "Build with AddressSanitizer and UBSan" OFF)
if(MRDFS_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The ubsan preset: UBSan alone, with the float checks that -fsanitize=undefined
# leaves out under GCC (a NaN or infinite time-out cast to an integer, say).
option(MRDFS_UBSAN "Build with UBSan only (float-cast-overflow and float-divide-by-zero included)" OFF)
if(MRDFS_UBSAN)
  add_compile_options(-fsanitize=undefined,float-cast-overflow,float-divide-by-zero -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=undefined,float-cast-overflow,float-divide-by-zero)
endif()

# The fuzz preset (clang-14 and libFuzzer): every library instrumented for
# coverage, with ASan and UBSan; tests/fuzz links the fuzzer into each target.
# The GCC-only flags above are then ignored, quietly.
option(MRDFS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; the fuzz preset)" OFF)
if(MRDFS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -Wno-unknown-warning-option -Wno-ignored-optimization-argument)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Install.cmake)

add_subdirectory(model)
add_subdirectory(checker)
add_subdirectory(generators)
add_subdirectory(certify)
add_subdirectory(report)
add_subdirectory(proofs)
add_subdirectory(properties)
add_subdirectory(experiments)
add_subdirectory(findings)
add_subdirectory(html)
add_subdirectory(cli)
add_subdirectory(python)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

option(MRDFS_BENCH "Build the Google Benchmark programs in bench/" ON)
if(MRDFS_BENCH)
  add_subdirectory(bench)
endif()
