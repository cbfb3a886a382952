#include "engine/multibody/avatar_system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/multibody/avatar_system_impl.h"
#include "engine/multibody/avatar_tree_plan.h"

namespace dhsim::engine {

const char* toString(Conversion conversion) {
  return conversion == Conversion::PerDof ? "per-dof" : "merged";
}

namespace {

/// Hands the planned tree to Simbody: one mobilized body per mobilizer, carrying its body's
/// lumped mass properties; fills mobods, body_frame and the mobilizers' infos.
void addMobilizedBodies(AvatarSystem::Impl& im, const models::AvatarModel& m,
                        const AvatarTreePlan& tree, const BodyMassProperties& bodies) {
  const auto& frames = m.frames();
  const std::vector<MobilizerPlan>& plans = tree.mobilizers;
  const std::vector<double>& mass = bodies.mass_kg;
  const std::vector<Eigen::Vector3d>& first_moment = bodies.first_moment_kg_m;
  const std::vector<Eigen::Matrix3d>& inertia_o = bodies.inertia_kg_m2;
  im.mobods.push_back(SimTK::GroundIndex);
  im.body_frame.assign(1, -1);
  for (const MobilizerPlan& plan : plans) im.body_frame.push_back(plan.frames.back());
  for (size_t p = 0; p < plans.size(); ++p) {
    const MobilizerPlan& plan = plans[p];
    const size_t b = p + 1;
    SimTK::MobilizedBody& parent = im.matter.updMobilizedBody(im.mobods[plan.parent_body]);
    SimTK::Body body = SimTK::Body::Massless();
    if (mass[b] > 0.0) {
      const Eigen::Matrix3d& I = inertia_o[b];
      body = SimTK::Body::Rigid(
          SimTK::MassProperties(mass[b], toSimTK(Eigen::Vector3d(first_moment[b] / mass[b])),
                                SimTK::Inertia(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                               SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)))));
    }
    const SimTK::Transform X_PF = toSimTK(plan.X_PF), X_BM = toSimTK(plan.X_BM);
    SimTK::MobilizedBodyIndex index;
    if (plan.kind == "Pin")
      index = SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    else if (plan.kind == "Slider")
      index = SimTK::MobilizedBody::Slider(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    else if (plan.kind == "Universal")
      index = SimTK::MobilizedBody::Universal(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    else if (plan.kind == "Gimbal")
      index = SimTK::MobilizedBody::Gimbal(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    else
      index = SimTK::MobilizedBody::Translation(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    im.mobods.push_back(index);
    MobilizerInfo& info = im.infos[p];
    info.kind = plan.kind;
    info.mass_kg = mass[b];
    for (int f : plan.frames) info.dofs.push_back(frames[f].dof);
  }
}

/// Each DOF's Simbody q and u index (every mobilizer has nq = nu) and each point's body and
/// station, in a system whose topology is realized.
void mapCoordinates(AvatarSystem::Impl& im, const models::AvatarModel& m,
                    const AvatarTreePlan& tree) {
  const auto& frames = m.frames();
  const std::vector<MobilizerPlan>& plans = tree.mobilizers;
  const SimTK::State& state = im.system.getDefaultState();
  for (size_t p = 0; p < plans.size(); ++p) {
    const SimTK::MobilizedBody& mb = im.mobod(static_cast<int>(p) + 1);
    const int first_q = mb.getFirstQIndex(state), first_u = mb.getFirstUIndex(state);
    if (first_q != first_u || mb.getNumQ(state) != mb.getNumU(state)) {
      throw std::logic_error("AvatarSystem: mobilizer with nq != nu");
    }
    for (size_t j = 0; j < plans[p].frames.size(); ++j) {
      im.dof_u[frames[plans[p].frames[j]].dof] = first_u + static_cast<int>(j);
    }
  }
  for (const models::Point& point : m.points()) {
    im.point_body.push_back(im.frame_body[point.frame]);
    im.point_station_B.push_back(toSimTK(im.X_BF[point.frame] * point.position_m));
  }
}

}  // namespace

AvatarSystem::AvatarSystem(std::shared_ptr<const models::AvatarModel> model, Conversion conversion,
                           const AvatarSystemOptions& options)
    : model_(std::move(model)),
      conversion_(conversion),
      options_(options),
      impl_(std::make_unique<Impl>()) {
  const models::AvatarModel& m = *model_;
  Impl& im = *impl_;
  AvatarTreePlan tree = planAvatarTree(m, conversion_);
  const BodyMassProperties bodies = lumpBodyMasses(m, tree, options_.equipment, im.infos);
  im.frame_body = std::move(tree.frame_body);
  im.X_BF = std::move(tree.X_BF);
  im.dof_sign = std::move(tree.dof_sign);
  im.dof_u.assign(m.numDofs(), -1);
  addMobilizedBodies(im, m, tree, bodies);
  if (options_.gravity) {
    const Eigen::Vector3d g = gravityVector_G_m_s2(options_);
    SimTK::Force::Gravity(im.forces, im.matter, SimTK::Vec3(g.x(), g.y(), g.z()));
  }
  im.system.realizeTopology();
  mapCoordinates(im, m, tree);
  addForceElements();
}

bool AvatarSystem::isGlobalDof(int dof) const {
  return model_->branches()[model_->dof(dof).branch].name == "global";
}

AvatarSystem::~AvatarSystem() = default;

int AvatarSystem::numBodies() const {
  return static_cast<int>(impl_->mobods.size()) - 1;
}
const std::vector<MobilizerInfo>& AvatarSystem::mobilizers() const {
  return impl_->infos;
}
const SimTK::MultibodySystem& AvatarSystem::system() const {
  return impl_->system;
}
SimTK::MultibodySystem& AvatarSystem::updSystem() {
  return impl_->system;
}
const SimTK::SimbodyMatterSubsystem& AvatarSystem::matter() const {
  return impl_->matter;
}
SimTK::GeneralForceSubsystem& AvatarSystem::updForces() {
  return impl_->forces;
}
int AvatarSystem::bodyOfFrame(int frame) const {
  return impl_->frame_body.at(frame);
}

SimTK::State AvatarSystem::makeState() const {
  SimTK::State state = impl_->system.getDefaultState();
  setQ(state, model_->neutralPosture());
  return state;
}

void AvatarSystem::setActuatorsEnabled(SimTK::State& state, bool enabled) const {
  if (!impl_->actuator_force.isValid()) return;
  impl_->forces.setForceIsDisabled(state, impl_->actuator_force, !enabled);
}

void AvatarSystem::lockDofs(SimTK::State& state, const std::vector<int>& dofs) const {
  std::vector<bool> lock(numDofs(), false);
  for (int k : dofs) lock.at(k) = true;
  for (size_t b = 0; b < impl_->infos.size(); ++b) {
    const MobilizerInfo& info = impl_->infos[b];
    const auto locked =
        std::count_if(info.dofs.begin(), info.dofs.end(), [&](int k) { return lock[k]; });
    if (locked == 0) continue;
    if (locked != static_cast<long>(info.dofs.size())) {
      throw std::invalid_argument("AvatarSystem::lockDofs: DOF '" + model_->dof(info.dofs[0]).name +
                                  "' shares a " + info.kind +
                                  " mobilizer with unlocked DOFs; use Conversion::PerDof");
    }
    for (int k : info.dofs) state.updU()[impl_->dof_u[k]] = 0.0;
    impl_->mobod(static_cast<int>(b) + 1).lock(state, SimTK::Motion::Position);
  }
  impl_->system.realize(state, SimTK::Stage::Velocity);
}

Eigen::Vector3d gravityVector_G_m_s2(const AvatarSystemOptions& options) {
  if (!options.gravity) return Eigen::Vector3d::Zero();
  const double a = options.ground_incline_rad;
  return kStandardGravity_m_s2 * Eigen::Vector3d(-std::sin(a), 0.0, -std::cos(a));
}

}  // namespace dhsim::engine
