#include "studies/report/result_report.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "engine/simulation/trajectory_io.h"
#include "studies/report/report_html.h"
#include "studies/report/report_motions.h"
#include "studies/report/report_viewer_assets.h"
#include "studies/report/summary_tables.h"

namespace dhsim::studies {
namespace {

namespace fs = std::filesystem;

/// Folders of a sweep that hold its machinery, not its results.
const std::set<std::string> kSweepInternals = {"cases", "logs", "records", "scenarios"};
constexpr size_t kListedFiles = 300;

/// The JSON object in `file`; throws std::runtime_error naming the file when it holds none.
nlohmann::json readJsonObject(const fs::path& file) {
  const std::string text = readFileBytes(file.string());
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON: " + e.what());
  }
  if (!json.is_object()) throw std::runtime_error(file.string() + ": not a JSON object");
  return json;
}

bool isSweepFolder(const fs::path& dir) {
  return fs::is_regular_file(dir / ".dhsim-sweep") && fs::is_regular_file(dir / "sweep.json");
}

bool hidden(const fs::path& p) {
  return p.filename().string().front() == '.';
}

/// Every regular file under `root` (relative, '/'-separated, sorted: the folder's own first),
/// leaving out hidden entries and, for a sweep, its internal folders.
std::vector<std::string> filesOf(const fs::path& root, bool sweep) {
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path rel = fs::relative(it->path(), root);
    if (hidden(it->path()) ||
        (sweep && it.depth() == 0 && it->is_directory() && kSweepInternals.count(rel.string()))) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && rel != "report.html") files.push_back(rel.generic_string());
  }
  std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    const bool a_top = a.find('/') == std::string::npos, b_top = b.find('/') == std::string::npos;
    return a_top != b_top ? a_top : a < b;
  });
  return files;
}

bool hasExtension(const std::string& file, const std::string& ext) {
  return file.size() > ext.size() && file.compare(file.size() - ext.size(), ext.size(), ext) == 0;
}

std::string stem(const std::string& file) {
  return file.substr(0, file.rfind('.'));
}

/// The plots among `files`: every .svg, and every .png without an .svg of the same name.
std::vector<std::string> plotsOf(const std::vector<std::string>& files) {
  std::set<std::string> svg_stems;
  for (const std::string& f : files)
    if (hasExtension(f, ".svg")) svg_stems.insert(stem(f));
  std::vector<std::string> plots;
  for (const std::string& f : files)
    if (hasExtension(f, ".svg") || (hasExtension(f, ".png") && !svg_stems.count(stem(f))))
      plots.push_back(f);
  return plots;
}

std::string folderOf(const std::string& file) {
  const size_t slash = file.rfind('/');
  return slash == std::string::npos ? "" : file.substr(0, slash);
}

std::string figuresHtml(const fs::path& root, const std::vector<std::string>& plots) {
  std::string html;
  std::optional<std::string> group;  // the subfolder whose plots are being listed
  for (const std::string& plot : plots) {
    if (folderOf(plot) != group) {
      if (group) html += "</div>\n";
      group = folderOf(plot);
      if (!group->empty()) html += "<h3>" + htmlEscape(*group) + "/</h3>\n";
      html += "<div class=\"plots\">\n";
    }
    const std::string mime = hasExtension(plot, ".svg") ? "image/svg+xml" : "image/png";
    html += "<figure data-file=\"" + htmlEscape(plot) + "\"><img alt=\"" + htmlEscape(plot) +
            "\" src=\"data:" + mime + ";base64," +
            base64Encode(readFileBytes((root / plot).string())) + "\"><figcaption><a href=\"" +
            htmlEscape(plot) + "\">" + htmlEscape(plot) + "</a></figcaption></figure>\n";
  }
  if (!plots.empty()) html += "</div>\n";
  return html;
}

std::string fileListHtml(const fs::path& root, const std::vector<std::string>& files) {
  std::string html = "<ul class=\"files\">\n";
  for (size_t i = 0; i < files.size() && i < kListedFiles; ++i) {
    const auto bytes = fs::file_size(root / files[i]);
    html += "<li><a href=\"" + htmlEscape(files[i]) + "\">" + htmlEscape(files[i]) +
            "</a> <span class=\"unit\">" + numberForReading(bytes / 1024.0) + " KiB</span></li>\n";
  }
  html += "</ul>\n";
  if (files.size() > kListedFiles)
    html += "<p class=\"meta\">and " + std::to_string(files.size() - kListedFiles) +
            " more files</p>\n";
  return html;
}

struct MotionsHtml {
  std::string sections;  ///< in the page's body
  std::string scripts;   ///< the glb data, at the page's end
  nlohmann::json data = nlohmann::json::array();
};

MotionsHtml motionsHtml(const fs::path& root) {
  MotionsHtml out;
  const std::vector<ReportMotion> motions = findReportMotions(root.string());
  for (size_t i = 0; i < motions.size(); ++i) {
    const ReportMotion& m = motions[i];
    const std::string section = "motion-" + std::to_string(i), glb = "glb-" + std::to_string(i);
    out.sections +=
        "<section class=\"motion\" id=\"" + section + "\" data-file=\"" + htmlEscape(m.glb_file) +
        "\"><h2>" + htmlEscape(m.title) + " <span class=\"unit\">(" + htmlEscape(m.glb_file) +
        ")</span></h2>\n<div class=\"motion-body\">" + "<div class=\"motion-viewer\"></div>" +
        (m.plot.is_null() ? "" : "<div class=\"motion-plot\"></div>") + "</div>\n" +
        "<noscript><p class=\"problem\">The 3D view needs JavaScript.</p></noscript>\n"
        "</section>\n";
    out.scripts += "<script type=\"application/octet-stream\" id=\"" + glb + "\">" +
                   base64Encode(readFileBytes((root / m.glb_file).string())) + "</script>\n";
    out.data.push_back({{"section", section},
                        {"glb", glb},
                        {"plot", m.plot},
                        {"map", m.map},
                        {"captions", m.captions}});
  }
  return out;
}

std::string statusClass(const std::string& status) {
  static const std::set<std::string> kGood = {"solved", "ok", "completed", "reached", "passed"};
  if (kGood.count(status)) return "status-ok";
  return status == "failed" || status == "not_solved" || status == "infeasible" ||
                 status == "out_of_range"
             ? "status-failed"
             : "";
}

std::string resultHeader(const std::string& name, const nlohmann::json& summary) {
  std::string html = "<h1>" + htmlEscape(name) + "</h1>\n<p class=\"meta\">";
  if (summary.contains("scenario") && summary["scenario"].is_string())
    html += "scenario " + htmlEscape(summary["scenario"].get<std::string>()) + " &middot; ";
  const std::string status = summary.contains("status") && summary["status"].is_string()
                                 ? summary["status"].get<std::string>()
                                 : "";
  if (!status.empty())
    html += "<span class=\"status " + statusClass(status) + "\">" + htmlEscape(status) + "</span>";
  html += "</p>\n";
  if (summary.contains("message") && summary["message"].is_string())
    html += "<p class=\"problem\">" + htmlEscape(summary["message"].get<std::string>()) + "</p>\n";
  return html;
}

/// The sweep's cases as a sortable table: id (linked to the case's report where it has one),
/// the axes' values, status, the case's numbers, the reason of a failure. A number that is the
/// same in every case is said once above the table instead of filling a column.
std::string sweepTableHtml(const fs::path& root, const nlohmann::json& sweep) {
  std::vector<std::string> axes, values;
  for (const nlohmann::json& a : sweep.value("axes", nlohmann::json::array()))
    axes.push_back(a.value("name", ""));
  const nlohmann::json rows = sweep.value("rows", nlohmann::json::array());
  for (const nlohmann::json& r : rows) {
    const nlohmann::json case_values = r.value("values", nlohmann::json::object());
    for (auto it = case_values.begin(); it != case_values.end(); ++it)
      if (std::find(values.begin(), values.end(), it.key()) == values.end())
        values.push_back(it.key());
  }
  std::sort(values.begin(), values.end());
  const auto valueOf = [](const nlohmann::json& row, const std::string& name) {
    const nlohmann::json case_values = row.value("values", nlohmann::json::object());
    return case_values.value(name, nlohmann::json());
  };
  std::vector<std::string> varying;
  std::string same;
  for (const std::string& v : values) {
    const nlohmann::json first = rows.empty() ? nlohmann::json() : valueOf(rows.front(), v);
    const bool constant =
        rows.size() >= 2 && std::all_of(rows.begin(), rows.end(),
                                        [&](const auto& r) { return valueOf(r, v) == first; });
    if (!constant) {
      varying.push_back(v);
      continue;
    }
    const std::string unit = unitOfName(v);
    same += std::string(same.empty() ? "" : ", ") + htmlEscape(v) + " " +
            htmlEscape(first.is_number()
                           ? numberForReading(first.get<double>())
                           : (first.is_string() ? first.get<std::string>() : first.dump())) +
            (unit.empty() ? "" : " " + htmlEscape(unit));
  }
  const bool any_reason = std::any_of(rows.begin(), rows.end(), [](const nlohmann::json& r) {
    return !r.value("reason", std::string()).empty();
  });

  std::string html =
      same.empty() ? "" : "<p class=\"meta\">The same in every case: " + same + "</p>\n";
  html += "<div class=\"table-box\"><table class=\"sortable sweep\"><thead><tr><th>case</th>";
  for (const std::string& a : axes) html += headerHtml(a);
  html += "<th>status</th>";
  for (const std::string& v : varying) html += headerHtml(v);
  html += headerHtml("wall_s") + (any_reason ? "<th>reason</th>" : "") + "</tr></thead><tbody>\n";
  for (const nlohmann::json& r : rows) {
    const std::string id = r.value("id", "");
    const bool has_report = !id.empty() && fs::is_regular_file(root / "cases" / id / "report.html");
    html += "<tr><td>" +
            (has_report
                 ? "<a href=\"cases/" + htmlEscape(id) + "/report.html\">" + htmlEscape(id) + "</a>"
                 : htmlEscape(id)) +
            "</td>";
    const nlohmann::json case_axes = r.value("axes", nlohmann::json::object());
    for (const std::string& a : axes) html += valueCellHtml(case_axes.value(a, nlohmann::json()));
    const std::string status = r.value("status", "");
    html += "<td class=\"status " + statusClass(status) + "\">" + htmlEscape(status) + "</td>";
    for (const std::string& v : varying) html += valueCellHtml(valueOf(r, v));
    html += valueCellHtml(r.value("wall_s", nlohmann::json()));
    if (any_reason) html += valueCellHtml(r.value("reason", nlohmann::json()));
    html += "</tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

std::string page(const std::string& title, const std::string& body, const std::string& tail) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"generator\" content=\"dhsim report\">\n<title>" +
         htmlEscape(title) + "</title>\n<style>\n" + inlineSafe(std::string(reportViewerStyle())) +
         "</style>\n</head>\n<body>\n" + body + tail + "<script>\n" +
         inlineSafe(std::string(reportViewerScript())) + "</script>\n</body>\n</html>\n";
}

std::string resultPage(const fs::path& root, const std::string& name) {
  const nlohmann::json summary = readJsonObject(root / "summary.json");
  const std::vector<std::string> files = filesOf(root, false);
  const std::vector<std::string> plots = plotsOf(files);
  const MotionsHtml motions = motionsHtml(root);
  std::string body = "<header>\n" + resultHeader(name, summary) + "</header>\n<main>\n";
  body += motions.sections;
  body += "<section id=\"summary\"><h2>Summary <span class=\"unit\">(summary.json)</span></h2>\n" +
          summaryTablesHtml(summary) + "</section>\n";
  if (!plots.empty())
    body += "<section id=\"plots\"><h2>Plots</h2>\n" + figuresHtml(root, plots) + "</section>\n";
  body += "<section id=\"files\"><h2>Files</h2>\n" + fileListHtml(root, files) +
          "</section>\n</main>\n";
  const std::string tail = "<script type=\"application/json\" id=\"dhsim-report-data\">" +
                           jsonForScript({{"motions", motions.data}}) + "</script>\n" +
                           motions.scripts;
  return page("dhsim report: " + name, body, tail);
}

std::string sweepPage(const fs::path& root, const std::string& folder_name) {
  const nlohmann::json sweep = readJsonObject(root / "sweep.json");
  const std::vector<std::string> files = filesOf(root, true);
  const std::vector<std::string> plots = plotsOf(files);
  std::string name, body, table;
  try {
    name = sweep.value("name", folder_name);
    body = "<header>\n<h1>" + htmlEscape(name) + "</h1>\n<p class=\"meta\">sweep of " +
           std::to_string(sweep.value("cases", 0)) + " cases &middot; " +
           std::to_string(sweep.value("failed", 0)) + " failed</p>\n</header>\n<main>\n";
    table = sweepTableHtml(root, sweep);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error((root / "sweep.json").string() + ": not a sweep table: " + e.what());
  }
  body +=
      "<section id=\"cases\"><h2>Cases <span class=\"unit\">(sweep.json; click a column to sort)"
      "</span></h2>\n" +
      table + "</section>\n";
  if (!plots.empty())
    body += "<section id=\"plots\"><h2>Plots</h2>\n" + figuresHtml(root, plots) + "</section>\n";
  body += "<section id=\"files\"><h2>Files</h2>\n" + fileListHtml(root, files) +
          "</section>\n</main>\n";
  const std::string tail = "<script type=\"application/json\" id=\"dhsim-report-data\">" +
                           jsonForScript({{"motions", nlohmann::json::array()}}) + "</script>\n";
  return page("dhsim sweep report: " + name, body, tail);
}

}  // namespace

std::string resultReportHtml(const std::string& dir, const std::string& name) {
  const fs::path root = fs::absolute(dir).lexically_normal();
  const fs::path folder = root.filename().empty() ? root.parent_path() : root;
  if (!fs::is_directory(folder)) throw std::invalid_argument(dir + " is not a folder");
  const std::string title = name.empty() ? folder.filename().string() : name;
  if (isSweepFolder(folder)) return sweepPage(folder, title);
  if (!fs::is_regular_file(folder / "summary.json"))
    throw std::invalid_argument(dir +
                                " is not a dhsim result folder (it has no summary.json) "
                                "nor a sweep folder (no .dhsim-sweep and sweep.json)");
  return resultPage(folder, title);
}

std::string writeResultReport(const std::string& dir, const std::string& name) {
  const std::string html = resultReportHtml(dir, name);
  const std::string path = (fs::path(dir) / "report.html").string();
  engine::writeFileAtomically(path, html);
  return path;
}

void writeReportOnCommit(ResultFolder& folder, std::ostream& warnings) {
  folder.writeOnCommit(
      "report.html",
      [](const std::string& partial_dir, const std::string& name) {
        writeResultReport(partial_dir, name);
      },
      warnings);
}

int openReportedResultFolder(std::optional<ResultFolder>& folder, const std::string& dir,
                             const std::string& command, bool report, std::ostream& err) {
  if (const int code = openResultFolder(folder, dir, command, err)) return code;
  if (report) writeReportOnCommit(*folder, err);
  return 0;
}

}  // namespace dhsim::studies
