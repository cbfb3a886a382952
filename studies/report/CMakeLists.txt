# The report page's script and style: npm installs the pinned packages into report_viewer/,
# esbuild bundles the viewer with three.js, and the bundle is compiled in as a string.
set(DHSIM_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report_viewer)
file(GLOB DHSIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${DHSIM_VIEWER_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${DHSIM_VIEWER_DIR}/node_modules/.package-lock.json
  COMMAND ${DHSIM_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR}
  DEPENDS ${DHSIM_VIEWER_DIR}/package.json ${DHSIM_VIEWER_DIR}/package-lock.json
  COMMENT "npm ci: the report viewer's pinned packages")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
  COMMAND ${DHSIM_NPM} run --silent build -- --log-level=warning
          --outfile=${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR}
  DEPENDS ${DHSIM_VIEWER_DIR}/node_modules/.package-lock.json ${DHSIM_VIEWER_SOURCES}
  COMMENT "esbuild: the report viewer")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
          -DSTYLE=${DHSIM_VIEWER_DIR}/src/report.css
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedReportViewer.cmake
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js ${DHSIM_VIEWER_DIR}/src/report.css
          ${PROJECT_SOURCE_DIR}/cmake/EmbedReportViewer.cmake
  COMMENT "Embedding the report viewer")
# Its own library: the literal is longer than -Wpedantic's 64 KiB.
add_library(dhsim_report_assets STATIC ${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp)
target_include_directories(dhsim_report_assets PUBLIC ${PROJECT_SOURCE_DIR})

dhsim_add_study(report
  SOURCES
    report_command.cpp
    report_html.cpp
    report_motions.cpp
    result_report.cpp
    summary_tables.cpp
  DEPENDS dhsim_studies_common
  PRIVATE dhsim_report_assets)
