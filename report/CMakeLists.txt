# What a run says: the JSON report of a sweep (written and read back, checked),
# the claims and tightness tables, JUnit, baselines and checkpoint files.
add_library(mrdfs_report
  src/report.cpp
  src/report_reader.cpp
  src/atomic_file.cpp
  src/baseline.cpp
  src/sample_report.cpp
)
add_library(mrdfs::report ALIAS mrdfs_report)
target_include_directories(mrdfs_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_report PUBLIC mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
mrdfs_install_library(mrdfs_report report HEADERS
  mrdfs/report/atomic_file.hpp
  mrdfs/report/baseline.hpp
  mrdfs/report/report.hpp
  mrdfs/report/report_reader.hpp
  mrdfs/report/sample_report.hpp
)
