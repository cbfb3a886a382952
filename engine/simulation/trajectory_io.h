#pragma once
// Trajectory files: OpenSim Storage (.sto, version 1, angles in degrees) and CSV (SI units,
// radians). Numbers are written in the shortest form that reads back to the same double, so a CSV
// round trip is bit-exact and a .sto round trip is exact up to the degree conversion.

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation/trajectory.h"
#include "models/avatar_model.h"

namespace dhsim::engine {

/// A trajectory file that cannot be read or written. The message names the file and, for a
/// problem at one place in it, the line ("<path>: line 9: ...").
class TrajectoryFileError : public std::runtime_error {
 public:
  /// `line` is 1-based; 0 for a problem with the whole file.
  TrajectoryFileError(const std::string& path, int line, const std::string& what);
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::string path_;
  int line_ = 0;
};

/// Says whether a column holds an angle (rad), angular rate (rad/s) or angular acceleration
/// (rad/s^2): those are degrees in a .sto file with inDegrees=yes. An empty predicate means none.
using ColumnPredicate = std::function<bool(const std::string& column)>;

/// Writes `t` as an OpenSim Storage file (version 1, as OpenSim 4 writes it): the line `name`,
/// version=1, nRows, nColumns (time included), inDegrees=yes, the `metadata` key=value lines,
/// endheader, a tab-separated header line starting with `time`, then one row per time (s).
/// Columns for which `is_angular` is true are converted rad -> deg (rad/s -> deg/s, ...); the
/// others are written as they are (SI). The file is written next to `path` under a temporary name
/// and renamed into place, so a failure leaves no partial file. Throws TrajectoryFileError on I/O
/// failure, on a value that is not finite, and on a name, column or metadata entry that would not
/// read back (empty, whitespace in a column name, a duplicate or reserved name, '=' in `name`).
void writeSto(const Trajectory& t, const std::string& path, const ColumnPredicate& is_angular,
              const std::string& name = "dhsim",
              const std::vector<std::pair<std::string, std::string>>& metadata = {});

/// Reads an OpenSim .sto or .mot file (Storage version 1, TimeSeriesTable version 3). Header lines
/// before endheader may come in any order; key=value lines version, nRows, nColumns (time
/// included), inDegrees (yes/no) and DataType (double only) are checked, other lines are ignored.
/// Columns are separated by tabs or runs of spaces; CRLF line ends and blank lines are accepted.
/// When inDegrees=yes, columns for which `is_angular` is true are converted deg -> rad. A file with
/// angular columns must say inDegrees. Throws TrajectoryFileError naming the file and line: missing
/// endheader, no `time` first column, a wrong number of values, a value that is not a number or not
/// finite, time not strictly increasing, nRows or nColumns that disagree with the data, an empty
/// file.
Trajectory readSto(const std::string& path, const ColumnPredicate& is_angular);

/// Writes `t` as CSV: the line `time,<columns>`, then one row per time; SI units (rad, not deg).
/// Same temporary-file-and-rename and checks as writeSto (column names must not hold commas,
/// quotes or line breaks). Reading it back with readCsv gives the same doubles bit for bit.
void writeCsv(const Trajectory& t, const std::string& path);

/// Reads a CSV file whose first line is `time,<columns>` (values in SI units, no conversion).
/// Spaces around fields, CRLF line ends, a UTF-8 byte-order mark, double-quoted header names and
/// blank lines are accepted. Throws TrajectoryFileError naming the file and line, as readSto.
Trajectory readCsv(const std::string& path);

/// Writes `content` to a temporary file beside `path` and renames it onto `path`, so that `path`
/// holds the whole old file or the whole new one; the temporary is removed when a step fails.
/// Throws TrajectoryFileError naming `path` and the step that failed.
void writeFileAtomically(const std::string& path, const std::string& content);

/// True for "q/X", "u/X" and "udot/X" where X is a revolute DOF of `model`. The predicate keeps
/// its own copy of the names, so it outlives `model`.
ColumnPredicate angularColumns(const models::AvatarModel& model);

}  // namespace dhsim::engine
