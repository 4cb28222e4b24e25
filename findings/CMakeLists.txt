# The findings page (docs/findings.md) from the JSON reports of verify and
# prove; reading reports and replaying their counterexamples, which the HTML
# report (html/) shares.
add_library(mrdfs_findings
  src/reports.cpp
  src/counterexample.cpp
  src/page.cpp
  src/beyond.cpp
)
add_library(mrdfs::findings ALIAS mrdfs_findings)
target_include_directories(mrdfs_findings PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrdfs_findings PUBLIC mrdfs::certify mrdfs::report mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json
                      PRIVATE mrdfs::properties mrdfs::generators fmt::fmt)
mrdfs_install_library(mrdfs_findings findings HEADERS
  mrdfs/findings/counterexample.hpp
  mrdfs/findings/page.hpp
  mrdfs/findings/reports.hpp
)
