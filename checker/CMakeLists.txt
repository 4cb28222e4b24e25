# State-space search over the model, traces, replay and certification. Knows no claim by name.
add_library(mrdfs_checker
  src/referee.cpp
  src/trace_evaluator.cpp
  src/protocol.cpp
  src/execution.cpp
  src/sample.cpp
  src/draw.cpp
  src/live.cpp
  src/trace.cpp
  src/search.cpp
  src/sweep.cpp
  src/report.cpp
)
add_library(mrdfs::checker ALIAS mrdfs_checker)
target_include_directories(mrdfs_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrdfs_checker PUBLIC mrdfs::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
