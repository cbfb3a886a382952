#include "engine/simulation/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dhsim::engine {

Trajectory::Trajectory(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void Trajectory::append(double time_s, const Eigen::VectorXd& values) {
  if (values.size() != numColumns()) {
    throw std::invalid_argument("Trajectory::append: " + std::to_string(values.size()) +
                                " values for " + std::to_string(numColumns()) + " columns");
  }
  if (!std::isfinite(time_s) || (!time_s_.empty() && time_s <= time_s_.back())) {
    throw std::invalid_argument("Trajectory::append: time " + std::to_string(time_s) +
                                " s does not increase");
  }
  time_s_.push_back(time_s);
  data_.emplace_back(values.data(), values.data() + values.size());
}

int Trajectory::findColumn(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd Trajectory::row(int r) const {
  return Eigen::Map<const Eigen::VectorXd>(data_.at(r).data(), numColumns());
}

double Trajectory::valueAt(int column, double t) const {
  if (time_s_.empty()) throw std::logic_error("Trajectory::valueAt: empty trajectory");
  if (t <= time_s_.front()) return data_.front()[column];
  if (t >= time_s_.back()) return data_.back()[column];
  const size_t hi =
      static_cast<size_t>(std::upper_bound(time_s_.begin(), time_s_.end(), t) - time_s_.begin());
  const size_t lo = hi - 1;
  const double s = (t - time_s_[lo]) / (time_s_[hi] - time_s_[lo]);
  return (1.0 - s) * data_[lo][column] + s * data_[hi][column];
}

}  // namespace dhsim::engine
