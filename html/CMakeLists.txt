# The HTML report: one self-contained page from a sweep's JSON report, with
# every refuted claim's smallest counterexample animated. Graphviz (libgvc)
# lays out the instances; the page's script and style sheet (assets/) are
# compiled in as string literals.
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)

set(MRDFS_HTML_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css)
set(MRDFS_HTML_ASSETS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/include/mrdfs/html/assets.hpp)
add_custom_command(
  OUTPUT ${MRDFS_HTML_ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DJS=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js
          -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css -DOUT=${MRDFS_HTML_ASSETS_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${MRDFS_HTML_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the HTML report's script and style sheet")

add_library(mrdfs_html
  src/layout.cpp
  src/frames.cpp
  src/page.cpp
  ${MRDFS_HTML_ASSETS_HEADER}
)
add_library(mrdfs::html ALIAS mrdfs_html)
target_include_directories(mrdfs_html PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(mrdfs_html PUBLIC mrdfs::findings mrdfs::certify mrdfs::report mrdfs::checker mrdfs::model nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::GVC fmt::fmt)
mrdfs_install_library(mrdfs_html html HEADERS
  mrdfs/html/frames.hpp
  mrdfs/html/layout.hpp
  mrdfs/html/page.hpp
)
