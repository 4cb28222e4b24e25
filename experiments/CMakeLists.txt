# The paper's Section V experiments (Figs. 6-10): the figures' points, their
# runs on the reference model, CSV and gnuplot scripts, gnuplot as a subprocess.
add_library(mrdfs_experiments
  src/section5.cpp
  src/gnuplot.cpp
  src/linear_bound_study.cpp
  src/reproduce.cpp
)
add_library(mrdfs::experiments ALIAS mrdfs_experiments)
target_include_directories(mrdfs_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrdfs_experiments PUBLIC mrdfs::proofs mrdfs::properties mrdfs::model nlohmann_json::nlohmann_json
                      PRIVATE mrdfs::report mrdfs::generators fmt::fmt Threads::Threads)
