#include "engine/multibody/multibody_twin.h"

#include <algorithm>
#include <stdexcept>

#include "engine/multibody/dual.h"
#include "engine/multibody/spatial_algebra.h"
#include "engine/multibody/twin_algorithms.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

MultibodyTwin::MultibodyTwin(const AvatarSystem& avatar)
    : model_(avatar.modelPtr()),
      passive_(avatar.passiveJoints()),
      spheres_(avatar.contactSpheres()),
      gravity_(gravityVector_G_m_s2(avatar.options())),
      external_loads_(avatar.externalLoads()),
      strength_(avatar.hasStrengthLimits() ? &avatar.strength() : nullptr) {
  const models::AvatarModel& m = *model_;
  frames_.resize(m.frames().size());
  for (size_t f = 0; f < m.frames().size(); ++f) {
    const models::DhFrame& row = m.frames()[f];
    TwinFrame& t = frames_[f];
    t.parent = row.parent;
    t.dof = row.dof;
    t.prismatic = row.type == models::JointType::Prismatic;
    const Eigen::Isometry3d x0 = row.transform(0.0);
    t.R_PF0 = x0.linear();
    t.p_PF0_m = x0.translation();
  }
  dof_frames_.resize(m.numDofs());
  for (int k = 0; k < m.numDofs(); ++k) dof_frames_[k] = m.dofFrame(k);

  auto lump = [&](int frame, double mass_kg, const Eigen::Vector3d& com_F,
                  const Eigen::Matrix3d& inertia_com_F) {
    TwinFrame& t = frames_[frame];
    t.mass_kg += mass_kg;
    t.first_moment_F_kg_m += mass_kg * com_F;
    t.inertia_F_kg_m2 += inertiaAboutOrigin(mass_kg, com_F, inertia_com_F);
  };
  for (const models::Segment& s : m.segments()) lump(s.frame, s.mass_kg, s.com_m, s.inertia_kg_m2);
  for (const EquipmentItem& item : avatar.options().equipment) {
    const int s = m.findSegment(item.segment);
    if (s < 0)
      throw std::invalid_argument("MultibodyTwin: equipment '" + item.name +
                                  "' on unknown segment");
    lump(m.segments()[s].frame, item.mass_kg, item.com_m, item.inertia_kg_m2);
  }

  for (const ExternalLoad& load : external_loads_)
    external_load_points_.push_back(m.findPoint(load.point));
  const ContactOptions& c = avatar.options().contact;
  contact_.stiffness_N_m2 = c.stiffness_N_m2;
  contact_.dissipation_s_m = c.dissipation_s_m;
  contact_.static_friction = c.static_friction;
  contact_.dynamic_friction = c.dynamic_friction;
  contact_.viscous_friction_s_m = c.viscous_friction;
  contact_.transition_velocity_m_s = c.transition_velocity_m_s;
  for (const ContactSphereInfo& s : spheres_) {
    if (std::find(contact_groups_.begin(), contact_groups_.end(), s.group) == contact_groups_.end())
      contact_groups_.push_back(s.group);
  }
}

const models::JointStrength& MultibodyTwin::strength() const {
  if (!strength_)
    throw std::logic_error(
        "MultibodyTwin::strength: the avatar's actuators have no strength model");
  return *strength_;
}

MultibodyTwin::StrengthLimits MultibodyTwin::strengthLimits(int dof, double q, double u) const {
  if (dof < 0 || dof >= numDofs())
    throw std::out_of_range("MultibodyTwin::strengthLimits: no DOF " + std::to_string(dof));
  using D = Dual<2>;
  D tau_min, tau_max;
  strength().limitsAt(dof, D::variable(q, 0), D::variable(u, 1), tau_min, tau_max);
  StrengthLimits out;
  out.tau_min = tau_min.v;
  out.tau_max = tau_max.v;
  out.dmin_dq = tau_min.d[0];
  out.dmin_du = tau_min.d[1];
  out.dmax_dq = tau_max.d[0];
  out.dmax_du = tau_max.d[1];
  return out;
}

MultibodyTwin::StrengthCurvature MultibodyTwin::strengthCurvature(int dof, double q,
                                                                  double u) const {
  if (dof < 0 || dof >= numDofs())
    throw std::out_of_range("MultibodyTwin::strengthCurvature: no DOF " + std::to_string(dof));
  using D1 = Dual<2>;
  using D2 = Dual<2, D1>;
  D2 tau_min, tau_max;
  strength().limitsAt(dof, D2::variable(D1::variable(q, 0), 0), D2::variable(D1::variable(u, 1), 1),
                      tau_min, tau_max);
  StrengthCurvature out;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      out.tau_min(a, b) = tau_min.d[a].d[b];
      out.tau_max(a, b) = tau_max.d[a].d[b];
    }
  }
  return out;
}

std::vector<std::vector<int>> MultibodyTwin::dofPaths() const {
  std::vector<std::vector<int>> paths(frames_.size());
  for (size_t f = 0; f < frames_.size(); ++f) {
    if (frames_[f].parent >= 0) paths[f] = paths[frames_[f].parent];
    if (frames_[f].dof >= 0) paths[f].push_back(frames_[f].dof);
  }
  return paths;
}

std::vector<TwinPointLoad> MultibodyTwin::externalLoadsAt(double t_s) const {
  std::vector<TwinPointLoad> out;
  externalLoadsAt(t_s, out);
  return out;
}

void MultibodyTwin::externalLoadsAt(double t_s, std::vector<TwinPointLoad>& loads) const {
  loads.resize(external_loads_.size());
  for (size_t i = 0; i < external_loads_.size(); ++i) {
    const ExternalLoad& load = external_loads_[i];
    loads[i].point = external_load_points_[i];
    loads[i].force_G_N = load.force_G_N ? load.force_G_N(t_s) : Eigen::Vector3d::Zero();
    loads[i].moment_G_Nm = load.moment_G_Nm ? load.moment_G_Nm(t_s) : Eigen::Vector3d::Zero();
  }
}

Eigen::Vector3d MultibodyTwin::pointPosition(const Eigen::VectorXd& q, int point) const {
  TwinWorkspace<double> ws(*this);
  twinPositions(*this, q.data(), ws);
  const models::Point& p = model_->points().at(point);
  return twinStation(ws, p.frame, p.position_m);
}

Eigen::MatrixXd MultibodyTwin::pointJacobian(const Eigen::VectorXd& q, int point) const {
  TwinWorkspace<double> ws(*this);
  twinPositions(*this, q.data(), ws);
  const models::Point& p = model_->points().at(point);
  const Eigen::Vector3d x = twinStation(ws, p.frame, p.position_m);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(3, numDofs());
  for (int f = p.frame; f >= 0; f = frames_[f].parent) {
    const TwinFrame& row = frames_[f];
    if (row.dof < 0) continue;
    Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), origin = Eigen::Vector3d::Zero();
    if (row.parent >= 0) {
      z = ws.R_GF[row.parent].col(2);
      origin = ws.p_GF_m[row.parent];
    }
    jac.col(row.dof) = row.prismatic ? z : Eigen::Vector3d(z.cross(x - origin));
  }
  return jac;
}

Eigen::VectorXd MultibodyTwin::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                               const Eigen::VectorXd& udot,
                                               const std::vector<TwinPointLoad>& loads) const {
  const int n = numDofs();
  if (q.size() != n || u.size() != n || udot.size() != n)
    throw std::invalid_argument(
        "MultibodyTwin::inverseDynamics: q, u and udot need numDofs entries");
  TwinWorkspace<double> ws(*this);
  Eigen::VectorXd tau(n);
  twinInverseDynamics(*this, q.data(), u.data(), udot.data(), loads, ws, tau.data());
  return tau;
}

std::vector<ContactLoad> MultibodyTwin::contactLoads(const Eigen::VectorXd& q,
                                                     const Eigen::VectorXd& u) const {
  TwinWorkspace<double> ws(*this);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(numDofs());
  twinPositions(*this, q.data(), ws);
  twinMotion(*this, u.data(), zero.data(), false, ws);
  std::vector<ContactLoad> out;
  for (const std::string& group : contact_groups_) {
    ContactLoad load;
    load.group = group;
    for (const ContactSphereInfo& s : spheres_) {
      if (s.group != group) continue;
      Eigen::Vector3d force, point;
      twinSphereContact(*this, s, ws, force, point);
      load.force_G_N += force;
      load.moment_G_Nm += point.cross(force);
    }
    setCentreOfPressure(load);
    out.push_back(load);
  }
  return out;
}

}  // namespace dhsim::engine
