#pragma once
// report.html: a result folder (or a sweep folder) as one page that opens from file:// with no
// network. Everything it shows is read from the folder's files, so the report of an old folder
// can be written at any time (`dhsim report DIR`):
//
//   - the summary (summary.json) as tables, names as the summary writes them, units from the
//     names' suffixes, numbers rounded for reading;
//   - each motion (studies/report/report_motions.h) in a 3D viewer with play/pause, speed and a
//   time
//     scrubber, beside the time series whose cursor follows it;
//   - every plot of the folder and its subfolders, the SVG where there is one, else the PNG;
//   - for a sweep: the table of its cases (sortable, each case linked to its own report) and the
//     sweep's plots;
//   - the list of the folder's files, linked.
// Plots and glb files are embedded (base64), as are the viewer's script and style, so the page
// is one file that can be moved or mailed alone; its file links are relative to the folder.

#include <optional>
#include <ostream>
#include <string>

#include "studies/common/result_folder.h"

namespace dhsim::studies {

/// The page for the result or sweep folder `dir`. Throws std::invalid_argument when `dir` is
/// neither (no summary.json and no sweep.json with a .dhsim-sweep marker), std::runtime_error
/// (or engine::TrajectoryFileError) when one of its files cannot be read.
/// The page is titled `name`, or the folder's own name when it is empty.
std::string resultReportHtml(const std::string& dir, const std::string& name = "");

/// Writes resultReportHtml(dir, name) to dir/report.html atomically; returns that path.
std::string writeResultReport(const std::string& dir, const std::string& name = "");

/// Has `folder` write its report.html as it is committed (ResultFolder::writeOnCommit); a page
/// that cannot be written is a warning on `warnings`.
void writeReportOnCommit(ResultFolder& folder, std::ostream& warnings);

/// Opens `folder` as the result folder `dir` of a command run (openResultFolder) and, unless
/// `report` is false, has it write report.html as it is committed. Returns 0, or the exit code
/// after printing why the folder cannot be opened.
int openReportedResultFolder(std::optional<ResultFolder>& folder, const std::string& dir,
                             const std::string& command, bool report, std::ostream& err);

}  // namespace dhsim::studies
