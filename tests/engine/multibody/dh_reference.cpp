#include "tests/engine/multibody/dh_reference.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dhsim::test {
namespace {

/// Q of a revolute joint (rotation about z) and of a prismatic one (translation along z).
Matrix4 jointQ(models::JointType type) {
  Matrix4 q = Matrix4::Zero();
  if (type == models::JointType::Revolute) {
    q(0, 1) = -1.0;
    q(1, 0) = 1.0;
  } else if (type == models::JointType::Prismatic) {
    q(2, 3) = 1.0;
  }
  return q;
}

/// Tr(X Y^T) without forming the product.
double traceXYt(const Matrix4& x, const Matrix4& y) {
  return x.cwiseProduct(y).sum();
}

}  // namespace

Eigen::VectorXd randomPosture(const models::AvatarModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.numDofs());
  for (int k = 0; k < model.numDofs(); ++k) {
    const auto& f = model.dof(k);
    const double wide = f.type == models::JointType::Prismatic ? 1.0 : M_PI;
    double lo = -wide, hi = wide;
    if (std::isfinite(f.lower) && std::isfinite(f.upper) && f.lower < f.upper) {
      lo = std::max(lo, f.lower);
      hi = std::min(hi, f.upper);
      if (lo >= hi) {
        lo = f.lower;
        hi = f.upper;
      }
    }
    q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

Matrix4 dhMatrix(double theta_rad, double d_m, double a_m, double alpha_rad) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  Matrix4 t;
  // clang-format off
  t << ct, -ca * st, sa * st, a_m * ct,
       st, ca * ct, -sa * ct, a_m * st,
       0.0, sa, ca, d_m,
       0.0, 0.0, 0.0, 1.0;
  // clang-format on
  return t;
}

Matrix4 rigidInverse(const Matrix4& transform) {
  Matrix4 inv = Matrix4::Identity();
  const Eigen::Matrix3d rt = transform.topLeftCorner<3, 3>().transpose();
  inv.topLeftCorner<3, 3>() = rt;
  inv.topRightCorner<3, 1>() = -rt * transform.topRightCorner<3, 1>();
  return inv;
}

Matrix4 pseudoInertia(double mass_kg, const Eigen::Vector3d& com_m,
                      const Eigen::Matrix3d& inertia_com_kg_m2) {
  const Eigen::Matrix3d e = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d inertia_origin =
      inertia_com_kg_m2 + mass_kg * (com_m.squaredNorm() * e - com_m * com_m.transpose());
  Matrix4 j = Matrix4::Zero();
  j.topLeftCorner<3, 3>() = 0.5 * inertia_origin.trace() * e - inertia_origin;
  j.topRightCorner<3, 1>() = mass_kg * com_m;
  j.bottomLeftCorner<1, 3>() = mass_kg * com_m.transpose();
  j(3, 3) = mass_kg;
  return j;
}

DhReference::DhReference(const models::AvatarModel& model) {
  const auto& frames = model.frames();
  const int n_frames = static_cast<int>(frames.size());
  frames_.resize(n_frames);
  int max_dof = -1;
  for (int i = 0; i < n_frames; ++i) {
    const auto& f = frames[i];
    if (f.parent >= i || f.parent < -1) {
      throw std::invalid_argument("DhReference: frame " + std::to_string(i) + " (" + f.name +
                                  ") has parent " + std::to_string(f.parent) +
                                  "; parents must come first");
    }
    const bool moving = f.type != models::JointType::Fixed;
    if (moving != (f.dof >= 0)) {
      throw std::invalid_argument("DhReference: frame " + f.name + " has type " +
                                  models::toString(f.type) + " but dof " + std::to_string(f.dof));
    }
    frames_[i] = {f.type, f.parent, f.dof, f.theta_rad, f.d_m, f.a_m, f.alpha_rad};
    max_dof = std::max(max_dof, f.dof);
  }
  num_dofs_ = max_dof + 1;
  dof_frame_.assign(num_dofs_, -1);
  stiffness_ = Eigen::VectorXd::Zero(num_dofs_);
  neutral_ = Eigen::VectorXd::Zero(num_dofs_);
  for (int i = 0; i < n_frames; ++i) {
    const int k = frames_[i].dof;
    if (k < 0) continue;
    if (dof_frame_[k] != -1) {
      throw std::invalid_argument("DhReference: dof " + std::to_string(k) + " on two frames");
    }
    dof_frame_[k] = i;
    stiffness_[k] = frames[i].stiffness;
    neutral_[k] = frames[i].neutral;
  }
  for (int k = 0; k < num_dofs_; ++k) {
    if (dof_frame_[k] < 0) {
      throw std::invalid_argument("DhReference: dof " + std::to_string(k) + " has no frame");
    }
  }

  dof_path_.assign(n_frames, {});
  dof_moves_frame_.assign(n_frames, std::vector<bool>(num_dofs_, false));
  for (int j = 0; j < n_frames; ++j) {
    std::vector<int> reversed;
    for (int f = j; f >= 0; f = frames_[f].parent) {
      if (frames_[f].dof >= 0) reversed.push_back(frames_[f].dof);
    }
    dof_path_[j].assign(reversed.rbegin(), reversed.rend());
    for (int k : dof_path_[j]) dof_moves_frame_[j][k] = true;
  }

  pseudo_inertia_.assign(n_frames, Matrix4::Zero());
  frame_has_mass_.assign(n_frames, false);
  for (const auto& s : model.segments()) {
    if (s.frame < 0 || s.frame >= n_frames) {
      throw std::invalid_argument("DhReference: segment " + s.name + " on bad frame");
    }
    Mass m;
    m.frame = s.frame;
    m.mass_kg = s.mass_kg;
    m.com_h.head<3>() = s.com_m;
    masses_.push_back(m);
    pseudo_inertia_[s.frame] += pseudoInertia(s.mass_kg, s.com_m, s.inertia_kg_m2);
    frame_has_mass_[s.frame] = true;
  }
  findSphericalStacks();
  for (const auto& p : model.points()) {
    Station st;
    st.frame = p.frame;
    st.position_h.head<3>() = p.position_m;
    points_.push_back(st);
  }
}

double DhReference::totalMass_kg() const {
  double total = 0.0;
  for (const auto& m : masses_) total += m.mass_kg;
  return total;
}

Matrix4 DhReference::localTransform(int frame, const Eigen::VectorXd& q) const {
  const Frame& f = frames_[frame];
  double theta = f.theta_rad, d = f.d_m;
  if (f.type == models::JointType::Revolute) theta += q[f.dof];
  if (f.type == models::JointType::Prismatic) d += q[f.dof];
  return dhMatrix(theta, d, f.a_m, f.alpha_rad);
}

DhPoses DhReference::poses(const Eigen::VectorXd& q) const {
  if (q.size() != num_dofs_) {
    throw std::invalid_argument("DhReference::poses: q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(num_dofs_));
  }
  DhPoses p;
  p.frame.resize(frames_.size());
  for (size_t i = 0; i < frames_.size(); ++i) {
    const int parent = frames_[i].parent;
    const Matrix4 t = localTransform(static_cast<int>(i), q);
    p.frame[i] = parent < 0 ? t : Matrix4(p.frame[parent] * t);
  }
  p.twist.resize(num_dofs_);
  for (int k = 0; k < num_dofs_; ++k) {
    const Frame& f = frames_[dof_frame_[k]];
    const Matrix4 a_prev = f.parent < 0 ? Matrix4::Identity() : p.frame[f.parent];
    p.twist[k] = a_prev * jointQ(f.type) * rigidInverse(a_prev);
  }
  return p;
}

void DhReference::findSphericalStacks() {
  const int n_frames = numFrames();
  std::vector<int> children(n_frames, 0);
  for (const Frame& f : frames_) {
    if (f.parent >= 0) ++children[f.parent];
  }
  // The DOF whose frame is the nearest moving ancestor of `frame`'s parent, collecting the frames
  // passed on the way (that DOF's frame included); -1 at the ground.
  auto previousDof = [&](int frame, std::vector<int>& passed) {
    for (int f = frames_[frame].parent; f >= 0; f = frames_[f].parent) {
      passed.push_back(f);
      if (frames_[f].dof >= 0) return frames_[f].dof;
    }
    return -1;
  };
  const DhPoses rest = poses(Eigen::VectorXd::Zero(num_dofs_));
  auto axisPoint = [&](int dof) -> Eigen::Vector3d {
    const int parent = frames_[dof_frame_[dof]].parent;
    return parent < 0 ? Eigen::Vector3d::Zero()
                      : Eigen::Vector3d(rest.frame[parent].block<3, 1>(0, 3));
  };
  auto distanceToAxis = [&](const Eigen::Vector3d& x, int dof) {
    const Eigen::Vector3d z = jointAxis(rest, dof);
    const Eigen::Vector3d r = x - axisPoint(dof);
    return (r - r.dot(z) * z).norm();
  };
  constexpr double kConcurrent_m = 1e-9;
  for (int c = 0; c < num_dofs_; ++c) {
    std::vector<int> passed;
    const int b = previousDof(dof_frame_[c], passed);
    if (b < 0) continue;
    const int a = previousDof(dof_frame_[b], passed);
    if (a < 0) continue;
    const int triple[3] = {a, b, c};
    bool revolute = true;
    for (int k : triple)
      revolute = revolute && frames_[dof_frame_[k]].type == models::JointType::Revolute;
    if (!revolute) continue;
    bool bare = true;
    for (int f : passed) bare = bare && !frame_has_mass_[f] && children[f] == 1;
    if (!bare) continue;
    // The closest points of a's and b's axis lines must coincide, and c's axis pass through them.
    const Eigen::Vector3d za = jointAxis(rest, a), zb = jointAxis(rest, b);
    const Eigen::Vector3d pa = axisPoint(a), pb = axisPoint(b);
    const double s_ab = za.dot(zb), gap = 1.0 - s_ab * s_ab;
    if (gap < 1e-12) continue;
    const Eigen::Vector3d w = pa - pb;
    const double s = (s_ab * zb.dot(w) - za.dot(w)) / gap;
    const double t = (zb.dot(w) - s_ab * za.dot(w)) / gap;
    const Eigen::Vector3d on_a = pa + s * za, on_b = pb + t * zb;
    if ((on_a - on_b).norm() > kConcurrent_m || distanceToAxis(on_a, c) > kConcurrent_m) continue;
    spherical_stacks_.push_back({a, b, c});
  }
}

double DhReference::sphericalLockMargin(const DhPoses& poses) const {
  double margin = M_PI / 2;
  for (const auto& stack : spherical_stacks_) {
    const double c = std::abs(jointAxis(poses, stack[0]).dot(jointAxis(poses, stack[2])));
    margin = std::min(margin, std::acos(std::min(1.0, c)));
  }
  return margin;
}

bool DhReference::dofMovesFrame(int dof, int frame) const {
  return dof_moves_frame_[frame][dof];
}

Matrix4 DhReference::frameDerivative(const DhPoses& poses, int frame, int dof) const {
  if (!dofMovesFrame(dof, frame)) return Matrix4::Zero();
  return poses.twist[dof] * poses.frame[frame];
}

Matrix4 DhReference::frameSecondDerivative(const DhPoses& poses, int frame, int dof_k,
                                           int dof_m) const {
  if (!dofMovesFrame(dof_k, frame) || !dofMovesFrame(dof_m, frame)) return Matrix4::Zero();
  // Both lie on frame's path; the one moving the other's frame is nearer the ground.
  const bool k_nearer = dofMovesFrame(dof_k, dof_frame_[dof_m]);
  const int upper = k_nearer ? dof_k : dof_m;
  const int lower = k_nearer ? dof_m : dof_k;
  return poses.twist[upper] * poses.twist[lower] * poses.frame[frame];
}

std::vector<Matrix4> DhReference::pathDerivatives(const DhPoses& poses, int frame) const {
  std::vector<Matrix4> d;
  d.reserve(dof_path_[frame].size());
  for (int k : dof_path_[frame]) d.push_back(frameDerivative(poses, frame, k));
  return d;
}

Eigen::Vector3d DhReference::jointAxis(const DhPoses& poses, int dof) const {
  const int parent = frames_[dof_frame_[dof]].parent;
  return parent < 0 ? Eigen::Vector3d::UnitZ()
                    : Eigen::Vector3d(poses.frame[parent].block<3, 1>(0, 2));
}

Eigen::Vector3d DhReference::pointPosition(const DhPoses& poses, int point) const {
  const Station& s = points_.at(point);
  return (poses.frame[s.frame] * s.position_h).head<3>();
}

Eigen::MatrixXd DhReference::pointJacobian(const DhPoses& poses, int point) const {
  const Station& s = points_.at(point);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(3, num_dofs_);
  for (int k : dof_path_[s.frame]) {
    jac.col(k) = (frameDerivative(poses, s.frame, k) * s.position_h).head<3>();
  }
  return jac;
}

Eigen::Vector3d DhReference::centerOfMass(const DhPoses& poses) const {
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const auto& m : masses_) {
    first_moment += m.mass_kg * (poses.frame[m.frame] * m.com_h).head<3>();
    total += m.mass_kg;
  }
  return first_moment / total;
}

Eigen::MatrixXd DhReference::massMatrix(const DhPoses& poses) const {
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(num_dofs_, num_dofs_);
  for (int j = 0; j < numFrames(); ++j) {
    if (!frame_has_mass_[j]) continue;
    const auto& path = dof_path_[j];
    const std::vector<Matrix4> d = pathDerivatives(poses, j);
    const Matrix4& inertia = pseudo_inertia_[j];
    for (size_t b = 0; b < path.size(); ++b) {
      const Matrix4 d_k_inertia = d[b] * inertia;
      for (size_t a = 0; a < path.size(); ++a) {
        mass(path[a], path[b]) += traceXYt(d_k_inertia, d[a]);
      }
    }
  }
  return mass;
}

std::vector<Eigen::MatrixXd> DhReference::velocityCoefficients(const DhPoses& poses) const {
  std::vector<Eigen::MatrixXd> h(num_dofs_, Eigen::MatrixXd::Zero(num_dofs_, num_dofs_));
  for (int j = 0; j < numFrames(); ++j) {
    if (!frame_has_mass_[j]) continue;
    const auto& path = dof_path_[j];
    const std::vector<Matrix4> d = pathDerivatives(poses, j);
    const Matrix4& inertia = pseudo_inertia_[j];
    for (int k : path) {
      for (int m : path) {
        const Matrix4 dd_inertia = frameSecondDerivative(poses, j, k, m) * inertia;
        for (size_t a = 0; a < path.size(); ++a) h[path[a]](k, m) += traceXYt(dd_inertia, d[a]);
      }
    }
  }
  return h;
}

Eigen::VectorXd DhReference::velocityTerm(const DhPoses& poses, const Eigen::VectorXd& qd) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(num_dofs_);
  for (int j = 0; j < numFrames(); ++j) {
    if (!frame_has_mass_[j]) continue;
    const auto& path = dof_path_[j];
    Matrix4 second = Matrix4::Zero();
    for (int k : path) {
      for (int m : path) second += frameSecondDerivative(poses, j, k, m) * (qd[k] * qd[m]);
    }
    const Matrix4 second_inertia = second * pseudo_inertia_[j];
    for (int i : path) v[i] += traceXYt(second_inertia, frameDerivative(poses, j, i));
  }
  return v;
}

Eigen::VectorXd DhReference::gravityTerm(const DhPoses& poses) const {
  const Vector4 g(0.0, 0.0, -kGravity_m_s2, 0.0);
  Eigen::VectorXd grav = Eigen::VectorXd::Zero(num_dofs_);
  for (const auto& m : masses_) {
    for (int i : dof_path_[m.frame]) {
      grav[i] -= m.mass_kg * g.dot(frameDerivative(poses, m.frame, i) * m.com_h);
    }
  }
  return grav;
}

Eigen::VectorXd DhReference::externalTerm(const DhPoses& poses,
                                          const std::vector<RefPointForce>& loads) const {
  Eigen::VectorXd ext = Eigen::VectorXd::Zero(num_dofs_);
  for (const auto& load : loads)
    ext -= pointJacobian(poses, load.point).transpose() * load.force_G_N;
  return ext;
}

Eigen::VectorXd DhReference::stiffnessTerm(const Eigen::VectorXd& q) const {
  return stiffness_.cwiseProduct(q - neutral_);
}

Eigen::VectorXd DhReference::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& qdd,
                                             const std::vector<RefPointForce>& loads,
                                             Terms terms) const {
  const DhPoses p = poses(q);
  Eigen::VectorXd tau = massMatrix(p) * qdd + externalTerm(p, loads);
  if (terms.velocity) tau += velocityTerm(p, qd);
  if (terms.gravity) tau += gravityTerm(p);
  if (terms.stiffness) tau += stiffnessTerm(q);
  return tau;
}

Eigen::VectorXd DhReference::forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& tau,
                                             const std::vector<RefPointForce>& loads,
                                             Terms terms) const {
  const DhPoses p = poses(q);
  Eigen::VectorXd bias = externalTerm(p, loads);
  if (terms.velocity) bias += velocityTerm(p, qd);
  if (terms.gravity) bias += gravityTerm(p);
  if (terms.stiffness) bias += stiffnessTerm(q);
  return massMatrix(p).ldlt().solve(tau - bias);
}

}  // namespace dhsim::test
