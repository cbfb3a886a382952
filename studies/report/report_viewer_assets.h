#pragma once
// The report page's script and style, built from studies/report/report_viewer/ (three.js and the
// viewer bundled by esbuild at build time, from the versions pinned in its package-lock.json)
// and compiled into dhsim, so that a report is written with no file or network beside the binary.

#include <string_view>

namespace dhsim::studies {

/// The bundled script (an IIFE; three.js's licence notice at its end).
std::string_view reportViewerScript();
/// The page's style sheet (studies/report/report_viewer/src/report.css).
std::string_view reportViewerStyle();

}  // namespace dhsim::studies
