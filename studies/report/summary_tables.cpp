#include "studies/report/summary_tables.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "studies/report/report_html.h"

namespace dhsim::studies {
namespace {

/// Every unit suffix dhsim's names end in (docs/results.md, "Names and units"), a compound one
/// whole: longer suffixes first, so that "_L_min" is found before "_min" and "_m_s" before "_s".
const std::array<std::pair<const char*, const char*>, 33> kUnitSuffixes = {{
    {"_ml_kg_min", "mL/(kg min)"},
    {"_J_kg_m", "J/(kg m)"},
    {"_steps_min", "steps/min"},
    {"_kg_m2", "kg/m\u00b2"},
    {"_W_m2", "W/m\u00b2"},
    {"_W_kg", "W/kg"},
    {"_m_s", "m/s"},
    {"_L_min", "L/min"},
    {"_L_h", "L/h"},
    {"_Nm", "N m"},
    {"_Ns", "N s"},
    {"_bpm", "bpm"},
    {"_pct", "%"},
    {"_fraction", "fraction"},
    {"_kcal", "kcal"},
    {"_min", "min"},
    {"_deg", "deg"},
    {"_rad", "rad"},
    {"_bw", "body weights"},
    {"_kJ", "kJ"},
    {"_km", "km"},
    {"_mm", "mm"},
    {"_cm", "cm"},
    {"_ms", "ms"},
    {"_kg", "kg"},
    {"_m2", "m\u00b2"},
    {"_s", "s"},
    {"_h", "h"},
    {"_m", "m"},
    {"_N", "N"},
    {"_W", "W"},
    {"_L", "L"},
    {"_J", "J"},
}};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isArrayOfObjects(const nlohmann::json& v) {
  return v.is_array() && !v.empty() &&
         std::all_of(v.begin(), v.end(), [](const nlohmann::json& e) { return e.is_object(); });
}

/// A value shown in one cell: a scalar, or an array of scalars.
bool isTableCell(const nlohmann::json& v) {
  return !v.is_object() && !isArrayOfObjects(v);
}

/// The scalars (and arrays of scalars) of `object` by dotted name, nested objects flattened.
void flatten(const nlohmann::json& object, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, name, out);
    } else if (isTableCell(*it)) {
      out.emplace_back(name, *it);
    }
  }
}

std::string lastPart(const std::string& dotted) {
  const size_t dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

std::string nameValueTable(const std::vector<std::pair<std::string, nlohmann::json>>& rows) {
  std::string html =
      "<div class=\"table-box\"><table class=\"summary\"><thead><tr><th>name</th><th>value</th>"
      "<th>unit</th></tr></thead><tbody>\n";
  for (const auto& [name, value] : rows) {
    html += "<tr><td>" + htmlEscape(name) + "</td>" + valueCellHtml(value) + "<td class=\"unit\">" +
            htmlEscape(unitOfName(lastPart(name))) + "</td></tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

std::string elementsTable(const nlohmann::json& elements) {
  std::vector<std::string> columns;
  std::vector<std::vector<std::pair<std::string, nlohmann::json>>> rows;
  for (const auto& e : elements) {
    rows.emplace_back();
    flatten(e, "", rows.back());
    for (const auto& cell : rows.back())
      if (std::find(columns.begin(), columns.end(), cell.first) == columns.end())
        columns.push_back(cell.first);
  }
  std::string html = "<div class=\"table-box\"><table class=\"sortable\"><thead><tr><th>#</th>";
  for (const auto& c : columns) html += headerHtml(c);
  html += "</tr></thead><tbody>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    html += "<tr><td class=\"number\" data-sort=\"" + std::to_string(r) + "\">" +
            std::to_string(r) + "</td>";
    for (const auto& c : columns) {
      const auto found = std::find_if(rows[r].begin(), rows[r].end(),
                                      [&](const auto& cell) { return cell.first == c; });
      html += found == rows[r].end() ? "<td></td>" : valueCellHtml(found->second);
    }
    html += "</tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

/// Each nested object and array of objects of `object` below `prefix`, as its own table.
void sectionTables(const nlohmann::json& object, const std::string& prefix, std::string& html) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (isArrayOfObjects(*it)) {
      html += "<h3>" + htmlEscape(name) + "</h3>\n" + elementsTable(*it);
    } else if (it->is_object() && !it->empty()) {
      std::vector<std::pair<std::string, nlohmann::json>> rows;
      for (auto member = it->begin(); member != it->end(); ++member)
        if (isTableCell(*member)) rows.emplace_back(member.key(), *member);
      if (!rows.empty()) html += "<h3>" + htmlEscape(name) + "</h3>\n" + nameValueTable(rows);
      sectionTables(*it, name, html);
    }
  }
}

}  // namespace

std::string valueCellHtml(const nlohmann::json& v) {
  if (v.is_number()) {
    const double x = v.get<double>();
    return "<td class=\"number\" data-sort=\"" + nlohmann::json(x).dump() + "\">" +
           numberForReading(x) + "</td>";
  }
  if (v.is_string()) return "<td>" + htmlEscape(v.get<std::string>()) + "</td>";
  if (v.is_null()) return "<td></td>";
  if (v.is_array()) {
    constexpr size_t kListed = 8;
    std::string text;
    if (v.size() <= kListed) {
      for (const auto& e : v) {
        if (!text.empty()) text += ", ";
        text += e.is_number() ? numberForReading(e.get<double>())
                              : (e.is_string() ? e.get<std::string>() : e.dump());
      }
    } else {
      text = std::to_string(v.size()) + " values";
      if (v.front().is_number() && v.back().is_number())
        text += ", from " + numberForReading(v.front().get<double>()) + " to " +
                numberForReading(v.back().get<double>());
    }
    return "<td>" + htmlEscape(text) + "</td>";
  }
  return "<td>" + htmlEscape(v.dump()) + "</td>";
}

std::string headerHtml(const std::string& name) {
  const std::string unit = unitOfName(lastPart(name));
  return "<th>" + htmlEscape(name) +
         (unit.empty() ? "" : " <span class=\"unit\">(" + htmlEscape(unit) + ")</span>") + "</th>";
}

std::string unitOfName(const std::string& name) {
  for (const auto& [suffix, unit] : kUnitSuffixes)
    if (endsWith(name, suffix)) return unit;
  if (endsWith(name, "_C")) return "\u00b0C";
  return "";
}

std::string summaryTablesHtml(const nlohmann::json& summary) {
  std::vector<std::pair<std::string, nlohmann::json>> top;
  for (auto it = summary.begin(); it != summary.end(); ++it)
    if (isTableCell(*it)) top.emplace_back(it.key(), *it);
  std::string html = top.empty() ? "" : nameValueTable(top);
  sectionTables(summary, "", html);
  return html;
}

}  // namespace dhsim::studies
