#pragma once
// Time plus named columns: the common currency of dhsim. Column names are "<kind>/<name>", for
// example "q/knee_flexion_r" (rad or m), "u/knee_flexion_r", "udot/...", "tau/..." (N m or N).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dhsim::engine {

class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<std::string> columns);

  /// Appends one row; `values` has one entry per column. Times must increase.
  void append(double time_s, const Eigen::VectorXd& values);

  int numRows() const { return static_cast<int>(time_s_.size()); }
  int numColumns() const { return static_cast<int>(columns_.size()); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& time_s() const { return time_s_; }
  double duration_s() const { return time_s_.empty() ? 0.0 : time_s_.back() - time_s_.front(); }

  /// Column index, or -1.
  int findColumn(const std::string& name) const;
  double value(int row, int column) const { return data_[row][column]; }
  Eigen::VectorXd row(int row) const;
  /// Column value at time t (s), linear between rows, held constant outside the time span.
  double valueAt(int column, double time_s) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> time_s_;
  std::vector<std::vector<double>> data_;
};

}  // namespace dhsim::engine
