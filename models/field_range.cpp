#include "models/field_range.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>

namespace dhsim::models {
namespace {

/// True if `field` (a pattern) matches `pattern`, where "*" in the pattern stands for one key: a
/// run of characters up to the next '.' or '['.
bool matches(const std::string& pattern, const std::string& field) {
  size_t p = 0, f = 0;
  while (p < pattern.size() && f < field.size()) {
    if (pattern[p] == '*') {
      ++p;
      while (f < field.size() && field[f] != '.' && field[f] != '[') ++f;
      continue;
    }
    if (pattern[p] != field[f]) return false;
    ++p;
    ++f;
  }
  return p == pattern.size() && f == field.size();
}

}  // namespace

std::string numberText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  if (value == std::floor(value) && std::abs(value) < 1e5) {
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

std::string fixedText(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string fieldPattern(const std::string& field) {
  std::string out;
  out.reserve(field.size());
  for (size_t i = 0; i < field.size(); ++i) {
    const char c = field[i];
    if (c == '[') {
      const size_t close = field.find(']', i);
      if (close == std::string::npos) return out + field.substr(i);
      out += "[]";
      i = close;
    } else if (c == ' ' && i + 1 < field.size() && field[i + 1] == '(') {
      const size_t close = field.find(')', i);
      if (close == std::string::npos) return out + field.substr(i);
      i = close;
    } else {
      out += c;
    }
  }
  return out;
}

std::string rangeViolation(const FieldRange& range, double value) {
  if (std::isnan(value)) return "= nan: must be a number";
  if (std::isinf(value) && range.infinite_allowed) return "";
  if (value >= range.min && value <= range.max) return "";
  std::string unit = range.unit == "1" ? "" : " " + range.unit;
  return "= " + numberText(value) + ": must lie in [" + numberText(range.min) + ", " +
         numberText(range.max) + "]" + unit + " (" + range.meaning + ")";
}

FieldRanges::FieldRanges(std::string format, std::vector<FieldRange> ranges)
    : format_(std::move(format)), ranges_(std::move(ranges)) {
  std::set<std::string> seen;
  for (const FieldRange& r : ranges_) {
    if (!seen.insert(r.field).second)
      throw std::logic_error(format_ + ": field " + r.field + " has two ranges");
    if (!(r.min <= r.max))
      throw std::logic_error(format_ + ": field " + r.field + " has min above max");
  }
}

const FieldRange& FieldRanges::of(const std::string& field) const {
  for (const FieldRange& r : ranges_)
    if (r.field == field) return r;
  const std::string pattern = fieldPattern(field);
  for (const FieldRange& r : ranges_)
    if (r.field == pattern) return r;
  for (const FieldRange& r : ranges_)
    if (r.field.find('*') != std::string::npos && matches(r.field, pattern)) return r;
  // An element of a list field ("loads[0].time[2]", "segments[1].inertia[4]") has the list's range.
  if (pattern.size() > 2 && pattern.compare(pattern.size() - 2, 2, "[]") == 0)
    return of(pattern.substr(0, pattern.size() - 2));
  throw std::logic_error(format_ + ": no documented range for the numeric field '" + field + "' (" +
                         pattern + ")");
}

std::string FieldRanges::violation(const std::string& field, double value) const {
  return rangeViolation(of(field), value);
}

std::string FieldRanges::markdown() const {
  std::ostringstream os;
  os << "## " << format_ << "\n\n| field | unit | min | max | meaning |\n|---|---|---|---|---|\n";
  for (const FieldRange& r : ranges_) {
    std::string min = numberText(r.min), max = numberText(r.max);
    if (r.infinite_allowed) {
      min = "-inf or " + min;
      max += " or inf";
    }
    os << "| `" << r.field << "` | " << r.unit << " | " << min << " | " << max << " | " << r.meaning
       << " |\n";
  }
  return os.str();
}

}  // namespace dhsim::models
