#include "engine/simulation/trajectory_io.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

namespace dhsim::engine {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;

std::string lineMessage(const std::string& path, int line, const std::string& what) {
  if (line > 0) return path + ": line " + std::to_string(line) + ": " + what;
  return path + ": " + what;
}

bool isSpace(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return lower(a) == lower(b);
}

std::string inQuotes(std::string_view s) {
  return "\"" + std::string(s) + "\"";
}

/// Shortest decimal form that reads back to the same double; independent of the C locale.
void appendNumber(std::string& out, double v) {
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, r.ptr);
}

std::string numberText(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

enum class ParseResult { Ok, NotANumber, OutOfRange };

/// Parses a whole token as a double (locale-independent; accepts a leading '+').
ParseResult parseDouble(std::string_view s, double& v) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return ParseResult::NotANumber;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size()) return ParseResult::NotANumber;
  if (r.ec == std::errc::result_out_of_range) return ParseResult::OutOfRange;
  if (r.ec != std::errc()) return ParseResult::NotANumber;
  return ParseResult::Ok;
}

/// Parses a whole token as a non-negative integer.
bool parseCount(std::string_view s, int& v) {
  if (s.empty()) return false;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && v >= 0;
}

std::vector<std::string_view> splitWhitespace(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::vector<std::string_view> splitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

/// Reads a text file line by line, counting lines from 1 and dropping CR and a UTF-8 BOM.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      throw TrajectoryFileError(path, 0, "is a folder, not a file");
    }
    in_.open(path, std::ios::binary);
    if (!in_) {
      throw TrajectoryFileError(path, 0,
                                std::string("cannot open for reading: ") + std::strerror(errno));
    }
  }

  /// Next line, or false at the end of the file.
  bool next(std::string& line) {
    if (!std::getline(in_, line)) {
      if (in_.bad()) throw TrajectoryFileError(path_, number_ + 1, "read error");
      return false;
    }
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    return true;
  }

  /// Next line that is not blank, or false at the end of the file.
  bool nextNonBlank(std::string& line) {
    while (next(line)) {
      if (!trim(line).empty()) return true;
    }
    return false;
  }

  int number() const { return number_; }

 private:
  std::string path_;
  std::ifstream in_;
  int number_ = 0;
};

/// Checks the column labels of a header line (the first one is time).
void checkLabels(const std::vector<std::string_view>& labels, const std::string& path, int line) {
  if (labels.empty() || !equalsIgnoreCase(labels[0], "time")) {
    throw TrajectoryFileError(path, line,
                              "the first column must be time, found " +
                                  (labels.empty() ? "nothing" : inQuotes(labels[0])));
  }
  std::unordered_set<std::string_view> seen;
  for (size_t c = 1; c < labels.size(); ++c) {
    if (labels[c].empty()) {
      throw TrajectoryFileError(path, line, "column " + std::to_string(c + 1) + " has no name");
    }
    if (equalsIgnoreCase(labels[c], "time") || !seen.insert(labels[c]).second) {
      throw TrajectoryFileError(path, line, "column " + inQuotes(labels[c]) + " appears twice");
    }
  }
}

/// Parses the data rows after the column header; `deg_to_rad[c]` says which columns to convert.
Trajectory readRows(LineReader& reader, const std::string& path,
                    const std::vector<std::string>& columns, const std::vector<bool>& deg_to_rad,
                    bool csv, int* num_rows) {
  Trajectory t(columns);
  const size_t expected = columns.size() + 1;
  Eigen::VectorXd values(static_cast<Eigen::Index>(columns.size()));
  double previous_time = 0.0;
  int previous_line = 0;
  std::string line;
  while (reader.nextNonBlank(line)) {
    const int n = reader.number();
    const std::vector<std::string_view> fields = csv ? splitCommas(line) : splitWhitespace(line);
    if (fields.size() != expected) {
      throw TrajectoryFileError(path, n,
                                "wrong number of values: expected " + std::to_string(expected) +
                                    " (time and " + std::to_string(columns.size()) +
                                    " columns), found " + std::to_string(fields.size()));
    }
    double time_s = 0.0;
    for (size_t c = 0; c < expected; ++c) {
      double v = 0.0;
      const ParseResult result = parseDouble(fields[c], v);
      if (result != ParseResult::Ok || !std::isfinite(v)) {
        const std::string where = "column " + inQuotes(c == 0 ? "time" : columns[c - 1]) + ": ";
        if (result == ParseResult::NotANumber) {
          throw TrajectoryFileError(
              path, n,
              where +
                  (fields[c].empty() ? "empty value" : inQuotes(fields[c]) + " is not a number"));
        }
        throw TrajectoryFileError(
            path, n,
            where + "value " + inQuotes(fields[c]) +
                (result == ParseResult::OutOfRange ? " is out of the range of a double"
                                                   : " is not finite"));
      }
      if (c == 0) {
        time_s = v;
      } else {
        values[static_cast<Eigen::Index>(c - 1)] = deg_to_rad[c - 1] ? v * kRadPerDeg : v;
      }
    }
    if (previous_line > 0 && !(time_s > previous_time)) {
      throw TrajectoryFileError(
          path, n,
          "time " + numberText(time_s) + " s is not strictly after the previous time " +
              numberText(previous_time) + " s (line " + std::to_string(previous_line) + ")");
    }
    t.append(time_s, values);
    previous_time = time_s;
    previous_line = n;
  }
  *num_rows = t.numRows();
  return t;
}

/// Rejects a trajectory that would not read back: bad column names, values that are not finite.
void checkWritable(const Trajectory& t, const std::string& path, bool csv) {
  std::unordered_set<std::string> seen;
  for (int c = 0; c < t.numColumns(); ++c) {
    const std::string& name = t.columns()[c];
    const std::string which = "column " + std::to_string(c) + " " + inQuotes(name);
    if (name.empty()) {
      throw TrajectoryFileError(path, 0, "column " + std::to_string(c) + " has an empty name");
    }
    for (char ch : name) {
      if (isSpace(ch) || std::iscntrl(static_cast<unsigned char>(ch)) ||
          (csv && (ch == ',' || ch == '"'))) {
        throw TrajectoryFileError(path, 0,
                                  which +
                                      ": the name holds a character that the file format uses "
                                      "as a separator");
      }
    }
    if (equalsIgnoreCase(name, "time")) {
      throw TrajectoryFileError(path, 0, which + ": the name is reserved for the time column");
    }
    if (!seen.insert(name).second) {
      throw TrajectoryFileError(path, 0, which + ": the name appears twice");
    }
  }
  for (int r = 0; r < t.numRows(); ++r) {
    for (int c = 0; c < t.numColumns(); ++c) {
      if (!std::isfinite(t.value(r, c))) {
        throw TrajectoryFileError(path, 0,
                                  "row " + std::to_string(r) + " (time " +
                                      numberText(t.time_s()[r]) + " s), column " +
                                      inQuotes(t.columns()[c]) + ": value " +
                                      numberText(t.value(r, c)) + " is not finite");
      }
    }
  }
}

bool isAngular(const ColumnPredicate& is_angular, const std::string& column) {
  return is_angular && is_angular(column);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  if (target.filename().empty()) throw TrajectoryFileError(path, 0, "the path names no file");
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  fs::path temporary = target;
  temporary.replace_filename("." + target.filename().string() + ".tmp" + std::to_string(stamp) +
                             "-" + std::to_string(counter.fetch_add(1)));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw TrajectoryFileError(path, 0,
                                "cannot create " + inQuotes(temporary.string()) +
                                    " for writing: " + std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      const int error = errno;
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw TrajectoryFileError(path, 0, std::string("write failed: ") + std::strerror(error));
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw TrajectoryFileError(path, 0, "cannot move the written file into place: " + ec.message());
  }
}

TrajectoryFileError::TrajectoryFileError(const std::string& path, int line, const std::string& what)
    : std::runtime_error(lineMessage(path, line, what)), path_(path), line_(line) {}

void writeSto(const Trajectory& t, const std::string& path, const ColumnPredicate& is_angular,
              const std::string& name,
              const std::vector<std::pair<std::string, std::string>>& metadata) {
  const std::string_view trimmed_name = trim(name);
  if (trimmed_name.empty() || name.find_first_of("=\r\n") != std::string::npos ||
      equalsIgnoreCase(trimmed_name, "endheader")) {
    throw TrajectoryFileError(path, 0,
                              "writeSto: name " + inQuotes(name) +
                                  " must be one non-empty line without '=' and not endheader");
  }
  for (const auto& [key, value] : metadata) {
    const std::string k = lower(key);
    if (key.empty() || key.find_first_of("= \t\r\n") != std::string::npos || k == "version" ||
        k == "nrows" || k == "ncolumns" || k == "indegrees" || k == "endheader" ||
        value.find_first_of("\r\n") != std::string::npos) {
      throw TrajectoryFileError(path, 0,
                                "writeSto: metadata " + inQuotes(key) + "=" + inQuotes(value) +
                                    " is not a one-line key=value with a free key");
    }
  }
  checkWritable(t, path, false);

  std::vector<double> scale(static_cast<size_t>(t.numColumns()), 1.0);
  for (int c = 0; c < t.numColumns(); ++c) {
    if (isAngular(is_angular, t.columns()[c])) scale[c] = kDegPerRad;
  }
  std::string out;
  out.reserve(static_cast<size_t>(t.numRows() + 8) * static_cast<size_t>(t.numColumns() + 1) * 24);
  out += name + "\nversion=1\nnRows=" + std::to_string(t.numRows()) +
         "\nnColumns=" + std::to_string(t.numColumns() + 1) + "\ninDegrees=yes\n";
  for (const auto& [key, value] : metadata) out += key + "=" + value + "\n";
  out += "endheader\ntime";
  for (const std::string& column : t.columns()) out += "\t" + column;
  out += "\n";
  for (int r = 0; r < t.numRows(); ++r) {
    appendNumber(out, t.time_s()[r]);
    for (int c = 0; c < t.numColumns(); ++c) {
      out += '\t';
      appendNumber(out, t.value(r, c) * scale[c]);
    }
    out += '\n';
  }
  writeFileAtomically(path, out);
}

Trajectory readSto(const std::string& path, const ColumnPredicate& is_angular) {
  LineReader reader(path);
  struct Count {
    int value = 0;
    int line = 0;
  };
  std::optional<Count> num_rows, num_columns;
  std::optional<bool> in_degrees;
  std::unordered_map<std::string, int> key_lines;
  bool any_text = false;
  bool found_endheader = false;
  std::string line;
  while (reader.next(line)) {
    const int n = reader.number();
    const std::string_view text = trim(line);
    if (!text.empty()) any_text = true;
    if (equalsIgnoreCase(text, "endheader")) {
      found_endheader = true;
      break;
    }
    const size_t eq = text.find('=');
    if (eq == std::string_view::npos) continue;  // the name line or free text
    const std::string key = lower(trim(text.substr(0, eq)));
    const std::string_view value = trim(text.substr(eq + 1));
    const std::string key_text(trim(text.substr(0, eq)));
    if (key != "version" && key != "nrows" && key != "ncolumns" && key != "indegrees" &&
        key != "datatype") {
      continue;
    }
    const auto [previous, inserted] = key_lines.emplace(key, n);
    if (!inserted) {
      throw TrajectoryFileError(
          path, n,
          key_text + " given twice (first on line " + std::to_string(previous->second) + ")");
    }
    if (key == "version" || key == "nrows" || key == "ncolumns") {
      int count = 0;
      if (!parseCount(value, count)) {
        throw TrajectoryFileError(
            path, n, key_text + "=" + std::string(value) + ": expected a non-negative integer");
      }
      if (key == "nrows") num_rows = Count{count, n};
      if (key == "ncolumns") num_columns = Count{count, n};
    } else if (key == "indegrees") {
      if (equalsIgnoreCase(value, "yes")) {
        in_degrees = true;
      } else if (equalsIgnoreCase(value, "no")) {
        in_degrees = false;
      } else {
        throw TrajectoryFileError(path, n, "inDegrees must be yes or no, found " + inQuotes(value));
      }
    } else if (!equalsIgnoreCase(value, "double")) {
      throw TrajectoryFileError(path, n,
                                "DataType=" + std::string(value) +
                                    ": only columns of plain numbers (double) can be read");
    }
  }
  if (!any_text && !found_endheader) throw TrajectoryFileError(path, 0, "empty file");
  if (!found_endheader) {
    throw TrajectoryFileError(path, reader.number(),
                              "end of file before the endheader line that ends the header");
  }
  const int endheader_line = reader.number();

  if (!reader.nextNonBlank(line)) {
    throw TrajectoryFileError(path, reader.number(),
                              "end of file before the column header line (time ...)");
  }
  const int header_line = reader.number();
  const std::vector<std::string_view> labels = splitWhitespace(line);
  checkLabels(labels, path, header_line);
  if (num_columns && num_columns->value != static_cast<int>(labels.size())) {
    throw TrajectoryFileError(path, num_columns->line,
                              "nColumns=" + std::to_string(num_columns->value) +
                                  " but the column header on line " + std::to_string(header_line) +
                                  " has " + std::to_string(labels.size()) +
                                  " columns (time included)");
  }
  std::vector<std::string> columns(labels.begin() + 1, labels.end());
  std::vector<bool> deg_to_rad(columns.size(), false);
  for (size_t c = 0; c < columns.size(); ++c) {
    if (!isAngular(is_angular, columns[c])) continue;
    if (!in_degrees) {
      throw TrajectoryFileError(path, endheader_line,
                                "no inDegrees=yes or inDegrees=no line before endheader, and "
                                "column " +
                                    inQuotes(columns[c]) +
                                    " is an angle: cannot tell degrees from radians");
    }
    deg_to_rad[c] = *in_degrees;
  }

  int rows_read = 0;
  Trajectory t = readRows(reader, path, columns, deg_to_rad, false, &rows_read);
  if (num_rows && num_rows->value != rows_read) {
    throw TrajectoryFileError(path, num_rows->line,
                              "nRows=" + std::to_string(num_rows->value) + " but the file has " +
                                  std::to_string(rows_read) + " data rows");
  }
  return t;
}

void writeCsv(const Trajectory& t, const std::string& path) {
  checkWritable(t, path, true);
  std::string out;
  out.reserve(static_cast<size_t>(t.numRows() + 1) * static_cast<size_t>(t.numColumns() + 1) * 24);
  out += "time";
  for (const std::string& column : t.columns()) out += "," + column;
  out += "\n";
  for (int r = 0; r < t.numRows(); ++r) {
    appendNumber(out, t.time_s()[r]);
    for (int c = 0; c < t.numColumns(); ++c) {
      out += ',';
      appendNumber(out, t.value(r, c));
    }
    out += '\n';
  }
  writeFileAtomically(path, out);
}

Trajectory readCsv(const std::string& path) {
  LineReader reader(path);
  std::string line;
  if (!reader.nextNonBlank(line)) throw TrajectoryFileError(path, 0, "empty file");
  const int header_line = reader.number();
  std::vector<std::string_view> labels = splitCommas(line);
  for (std::string_view& label : labels) {
    if (label.size() >= 2 && label.front() == '"' && label.back() == '"') {
      label = label.substr(1, label.size() - 2);
    }
  }
  checkLabels(labels, path, header_line);
  const std::vector<std::string> columns(labels.begin() + 1, labels.end());
  int rows_read = 0;
  return readRows(reader, path, columns, std::vector<bool>(columns.size(), false), true,
                  &rows_read);
}

ColumnPredicate angularColumns(const models::AvatarModel& model) {
  std::unordered_set<std::string> revolute;
  for (const models::DhFrame& frame : model.frames()) {
    if (frame.type == models::JointType::Revolute && frame.dof >= 0) revolute.insert(frame.name);
  }
  return [revolute = std::move(revolute)](const std::string& column) {
    const size_t slash = column.find('/');
    if (slash == std::string::npos) return false;
    const std::string_view kind = std::string_view(column).substr(0, slash);
    if (kind != "q" && kind != "u" && kind != "udot") return false;
    return revolute.count(column.substr(slash + 1)) > 0;
  };
}

}  // namespace dhsim::engine
