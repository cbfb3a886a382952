#include "engine/posture/resolved_posture_problem.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/posture/human_performance_measures.h"
#include "models/joint_strength.h"

namespace dhsim::engine {
namespace {

/// Circumscribing scale of the obstacle superquadric: its unit level set contains the box.
const double kBoxScale = std::pow(3.0, 1.0 / kBoxExponent);

std::string vecText(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

/// Index of the avatar's point `name`, read from problem field `field`.
int pointIndex(const models::AvatarModel& m, const std::string& name, const std::string& field) {
  const int i = m.findPoint(name);
  if (i < 0) {
    throw std::invalid_argument("posture problem: " + field + " = '" + name +
                                "': unknown point of avatar " + m.source());
  }
  return i;
}

void checkFinite(const Eigen::Vector3d& v, const std::string& field) {
  if (!v.allFinite())
    throw std::invalid_argument("posture problem: " + field + " = " + vecText(v) +
                                " must be finite");
}

/// The point targets and the direction targets.
void resolveTargets(const models::AvatarModel& m, const PostureProblem& p,
                    ResolvedPostureProblem& r) {
  for (size_t i = 0; i < p.targets.size(); ++i) {
    const std::string f = "targets[" + std::to_string(i) + "]";
    const int point = pointIndex(m, p.targets[i].point, f + ".point");
    checkFinite(p.targets[i].position_G_m, f + ".position_G_m (" + p.targets[i].point + ")");
    r.targets.push_back({point, p.targets[i].position_G_m, {true, true, true}});
  }
  for (size_t i = 0; i < p.directions.size(); ++i) {
    const DirectionTarget& d = p.directions[i];
    const std::string f = "directions[" + std::to_string(i) + "]";
    const int point = pointIndex(m, d.point, f + ".point");
    checkFinite(d.axis_F, f + ".axis_F");
    checkFinite(d.direction_G, f + ".direction_G");
    if (d.axis_F.norm() < 1e-12 || d.direction_G.norm() < 1e-12)
      throw std::invalid_argument("posture problem: " + f +
                                  ": axis_F and direction_G must be non-zero");
    if (!(d.tolerance_rad > 0.0 && d.tolerance_rad < M_PI)) {
      throw std::invalid_argument("posture problem: " + f + ".tolerance_rad = " +
                                  std::to_string(d.tolerance_rad) + " must lie in (0, pi)");
    }
    r.directions.push_back(
        {point, d.axis_F.normalized(), d.direction_G.normalized(), std::cos(d.tolerance_rad)});
  }
}

/// The points kept above the floor and out of the obstacle boxes, each box as a superquadric.
void resolveFloorAndObstacles(const models::AvatarModel& m, const PostureProblem& p,
                              ResolvedPostureProblem& r) {
  for (size_t i = 0; i < p.above_floor.size(); ++i)
    r.floors.push_back(pointIndex(m, p.above_floor[i], "above_floor[" + std::to_string(i) + "]"));
  if (!std::isfinite(p.floor_z_m))
    throw std::invalid_argument("posture problem: floor_z_m = " + std::to_string(p.floor_z_m) +
                                " must be finite");
  r.floor_z = p.floor_z_m;
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const ObstacleBox& b = p.obstacles[i];
    const std::string f = "obstacles[" + std::to_string(i) + "] (" + b.name + ")";
    checkFinite(b.lower_G_m, f + ".lower_G_m");
    checkFinite(b.upper_G_m, f + ".upper_G_m");
    if (!((b.upper_G_m - b.lower_G_m).array() > 0.0).all()) {
      throw std::invalid_argument("posture problem: " + f + ": empty or inverted box, lower " +
                                  vecText(b.lower_G_m) + " upper " + vecText(b.upper_G_m));
    }
    for (size_t j = 0; j < b.points.size(); ++j) {
      const int point = pointIndex(m, b.points[j], f + ".points[" + std::to_string(j) + "]");
      r.boxes.push_back({0.5 * (b.lower_G_m + b.upper_G_m),
                         0.5 * kBoxScale * (b.upper_G_m - b.lower_G_m), point});
    }
  }
}

void checkWeights(const models::AvatarModel& m, const models::JointStrength* strength,
                  const MeasureWeights& w) {
  for (const auto& [name, value] : {std::pair<const char*, double>{"displacement", w.displacement},
                                    {"discomfort", w.discomfort},
                                    {"effort", w.effort},
                                    {"potential", w.potential}}) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      throw std::invalid_argument("posture problem: weights." + std::string(name) + " = " +
                                  std::to_string(value) + " must be finite and >= 0");
    }
  }
  if (w.displacement + w.discomfort + w.effort + w.potential <= 0.0)
    throw std::invalid_argument("posture problem: weights: at least one measure must be weighted");
  if (w.effort > 0.0 && !strength) {
    throw std::invalid_argument("posture problem: weights.effort = " + std::to_string(w.effort) +
                                ": avatar " + m.source() + " has no strength data");
  }
}

/// The measures' neutral posture, the reach tolerance and the iteration limit.
void resolveNeutralAndLimits(const models::AvatarModel& m, const PostureProblem& p,
                             ResolvedPostureProblem& r) {
  const int n = m.numDofs();
  if (p.neutral.size() == 0) {
    r.neutral = comfortableNeutral(m);
  } else {
    if (p.neutral.size() != n || !p.neutral.allFinite()) {
      throw std::invalid_argument("posture problem: neutral has " +
                                  std::to_string(p.neutral.size()) + " entries (the avatar " +
                                  std::to_string(n) + " DOFs) or a non-finite value");
    }
    r.neutral = p.neutral;
  }
  if (!(p.reach_tolerance_m > 0.0))
    throw std::invalid_argument("posture problem: reach_tolerance_m = " +
                                std::to_string(p.reach_tolerance_m) + " must be positive");
  if (p.max_iterations < 1)
    throw std::invalid_argument("posture problem: max_iterations = " +
                                std::to_string(p.max_iterations) + " must be positive");
  r.reach_tolerance = p.reach_tolerance_m;
  r.max_iterations = p.max_iterations;
}

/// The locked DOFs' values in q_base, and which DOFs are free, measured and actuated.
void resolveFreeDofs(const AvatarSystem& avatar, const models::JointStrength* strength,
                     const PostureProblem& p, ResolvedPostureProblem& r) {
  const models::AvatarModel& m = avatar.model();
  const int n = m.numDofs();
  r.q_base = r.neutral;
  std::vector<bool> locked(n, false);
  for (const auto& [name, value] : p.locked_dofs) {
    const int f = m.findFrame(name);
    if (f < 0 || m.frames()[f].dof < 0)
      throw std::invalid_argument("posture problem: locked_dofs." + name + ": unknown DOF of " +
                                  m.source());
    const models::DhFrame& frame = m.frames()[f];
    if (!std::isfinite(value) || value < frame.lower || value > frame.upper) {
      throw std::invalid_argument("posture problem: locked_dofs." + name + " = " +
                                  std::to_string(value) + " lies outside its limits [" +
                                  std::to_string(frame.lower) + ", " + std::to_string(frame.upper) +
                                  "]");
    }
    locked[frame.dof] = true;
    r.q_base[frame.dof] = value;
  }
  r.gamma.assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    if (!locked[k]) r.free.push_back(k);
    const models::DhFrame& f = m.dof(k);
    if (!locked[k] && !avatar.isGlobalDof(k) && std::isfinite(f.lower) && std::isfinite(f.upper) &&
        f.upper > f.lower) {
      r.measured.push_back(k);
      r.gamma[k] = discomfortWeight(f.name);
    }
    if (!locked[k] && strength && strength->isActuated(k)) r.actuated.push_back(k);
  }
}

/// Diagonal scaling of the variables by the quadratic part of the measure at neutral, so that
/// Marler's weights (arm 1, spine 1e4, clavicle 1e8) do not make the problem ill-conditioned.
void scaleVariables(const models::AvatarModel& m, ResolvedPostureProblem& r) {
  const MeasureWeights& w = r.weights;
  const int nf = static_cast<int>(r.free.size());
  r.scale = Eigen::VectorXd::Ones(nf);
  std::vector<double> h(nf, 0.0);
  std::vector<double> positive;
  for (int i = 0; i < nf; ++i) {
    const int k = r.free[i];
    const models::DhFrame& f = m.dof(k);
    if (r.gamma[k] == 0.0) continue;
    const double span = f.upper - f.lower;
    h[i] = w.displacement + w.discomfort * r.gamma[k] / (kDiscomfortScale * span * span);
    positive.push_back(h[i]);
  }
  if (!positive.empty()) {
    std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
    const double h_ref = positive[positive.size() / 2];
    for (int i = 0; i < nf; ++i)
      r.scale[i] = h[i] > 0.0 ? std::sqrt(std::max(h[i] / h_ref, 1e-4)) : 1.0;
    if (w.effort == 0.0 && w.potential == 0.0) r.objective_scale = 1.0 / h_ref;
  }
}

}  // namespace

ResolvedPostureProblem resolvePostureProblem(const AvatarSystem& avatar,
                                             const models::JointStrength* strength,
                                             const PostureProblem& problem) {
  const models::AvatarModel& m = avatar.model();
  ResolvedPostureProblem r;
  resolveTargets(m, problem, r);
  resolveFloorAndObstacles(m, problem, r);
  checkWeights(m, strength, problem.weights);
  r.weights = problem.weights;
  resolveNeutralAndLimits(m, problem, r);
  resolveFreeDofs(avatar, strength, problem, r);
  scaleVariables(m, r);
  return r;
}

Eigen::VectorXd startPosture(const AvatarSystem& avatar, const ResolvedPostureProblem& r,
                             const Eigen::VectorXd& warm_start) {
  if (warm_start.size() == 0) return r.q_base;
  if (warm_start.size() != avatar.numDofs() || !warm_start.allFinite()) {
    throw std::invalid_argument("posture prediction: warm_start has " +
                                std::to_string(warm_start.size()) + " entries (the avatar " +
                                std::to_string(avatar.numDofs()) + " DOFs) or a non-finite value");
  }
  Eigen::VectorXd q = r.q_base;
  for (int k : r.free) q[k] = warm_start[k];
  return q;
}

void findMovingAxes(const AvatarSystem& avatar, SimTK::State& state, ResolvedPostureProblem& r,
                    const Eigen::VectorXd& start) {
  if (r.targets.empty()) return;
  const models::AvatarModel& m = avatar.model();
  std::vector<Eigen::VectorXd> postures{start, start, start};
  unsigned seed = 12345u;
  for (int trial = 1; trial < 3; ++trial) {
    for (int k : r.free) {
      const models::DhFrame& f = m.dof(k);
      seed = seed * 1664525u + 1013904223u;
      const double u = 0.1 + 0.8 * (seed >> 8) / double(1u << 24);
      if (std::isfinite(f.lower) && std::isfinite(f.upper))
        postures[trial][k] = f.lower + u * (f.upper - f.lower);
      else
        postures[trial][k] += u - 0.5;
    }
  }
  for (auto& t : r.targets) std::fill(t.moves, t.moves + 3, false);
  for (const Eigen::VectorXd& q : postures) {
    avatar.setQ(state, q);
    for (auto& t : r.targets) {
      const Eigen::MatrixXd j = avatar.pointJacobian(state, t.point);
      for (int c = 0; c < 3; ++c) {
        double norm = 0.0;
        for (int k : r.free) norm = std::max(norm, std::abs(j(c, k)));
        t.moves[c] = t.moves[c] || norm > 1e-12;
      }
    }
  }
}

}  // namespace dhsim::engine
