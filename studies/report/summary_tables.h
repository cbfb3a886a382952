#pragma once
// A result's summary.json as HTML tables: names as the summary writes them, the unit read off the
// name's suffix (dhsim's convention: `speed_m_s` is in m/s, `core_C` in degrees Celsius), numbers
// rounded for reading.

#include <nlohmann/json.hpp>
#include <string>

namespace dhsim::studies {

/// The unit a summary name's suffix gives ("m/s" for "gait_speed_m_s", "%" for "stance_pct"), or
/// "" when the name has none.
std::string unitOfName(const std::string& name);

/// One table cell of `value`: a number rounded for reading with its full value in data-sort
/// (right-aligned), text escaped, a short array of scalars listed, a long one summarized.
std::string valueCellHtml(const nlohmann::json& value);

/// `name` as a table header, its unit (unitOfName) after it.
std::string headerHtml(const std::string& name);

/// The tables of `summary`: its top-level scalars in one, each nested object in its own under an
/// <h3> of its name (its scalars by dotted name), each array of objects as a table of one row per
/// element. Numbers are rounded for reading; each numeric cell keeps its full value in data-sort.
std::string summaryTablesHtml(const nlohmann::json& summary);

}  // namespace dhsim::studies
