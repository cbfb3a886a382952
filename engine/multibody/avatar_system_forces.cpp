// AvatarSystem's force elements (passive joints, contact spheres, joint actuators, external loads)
// and the queries about them (avatar_system.h).

#include "engine/multibody/avatar_system.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "engine/multibody/avatar_system_impl.h"
#include "engine/multibody/passive_joint_force.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

namespace {

/// The passive joints of every non-global DOF (system_options.h: PassiveJointOptions), their stop
/// gains and damping scaled with the inertia each joint moves at neutral: into im.passive_joints
/// and, as one force element, into the force subsystem.
void addPassiveJoints(const AvatarSystem& avatar, AvatarSystem::Impl& im) {
  const models::AvatarModel& m = avatar.model();
  const int n = m.numDofs();
  const PassiveJointOptions& o = avatar.options().passive;
  const double w_stop = 2.0 * SimTK::Pi * o.stop_frequency_hz;
  const double w_damp = 2.0 * SimTK::Pi * o.damping_frequency_hz;
  std::vector<PassiveJointParameters> joints;
  for (int k = 0; k < n; ++k) {
    if (avatar.isGlobalDof(k)) continue;
    const models::DhFrame& f = m.dof(k);
    const double inertia = im.neutral_inertia[k];
    PassiveJoint j;
    j.dof = k;
    j.lower = f.lower;
    j.upper = f.upper;
    j.neutral = f.neutral;
    j.stop_gain = inertia * w_stop * w_stop;
    j.stop_width = o.stop_width_rad;
    j.stiffness = o.stiffness ? f.stiffness : 0.0;
    j.damping = 2.0 * o.damping_ratio * inertia * w_damp;
    im.passive_joints.push_back(j);
    PassiveJointParameters p;
    static_cast<PassiveJoint&>(p) = j;
    p.u_index = im.dof_u[k];
    p.sign = im.dof_sign[k];
    joints.push_back(p);
  }
  SimTK::Force::Custom(im.forces, new PassiveJointForce(std::move(joints)));
}

/// Index of a point that the contact spheres are placed by.
int contactPoint(const models::AvatarModel& m, const std::string& name) {
  const int p = m.findPoint(name);
  if (p < 0) {
    throw std::invalid_argument("contact: the avatar has no point '" + name + "' (" + m.source() +
                                ")");
  }
  return p;
}

/// A contact sphere of `radius` (m) in contact group `group`, fixed to the body of point
/// `point_on_body` with its centre at centre_G (ground) in the neutral posture.
void addContactSphere(AvatarSystem::Impl& im, const SimTK::State& neutral, const ContactOptions& c,
                      const std::string& group, int point_on_body, const Eigen::Vector3d& centre_G,
                      double radius) {
  const int body = im.point_body[point_on_body];
  const SimTK::MobilizedBody& mb = im.mobod(body);
  const SimTK::Vec3 centre_B =
      mb.getBodyTransform(neutral).shiftBaseStationToFrame(toSimTK(centre_G));
  im.contact.addSphere(im.forces, im.matter.updMobilizedBody(im.mobods[body]), body, group,
                       centre_B, radius, c);
}

/// The six spheres of foot `s` ("r" or "l"), sized with the foot's length: two under the heel,
/// one under each of the first and fifth metatarsal heads, two under the toes.
void addFootSpheres(const AvatarSystem& avatar, AvatarSystem::Impl& im, const SimTK::State& neutral,
                    const std::string& s) {
  const models::AvatarModel& m = avatar.model();
  const ContactOptions& c = avatar.options().contact;
  auto at = [&](int p) { return avatar.pointPosition(neutral, p); };
  auto addSphere = [&](const std::string& group, int point_on_body, const Eigen::Vector3d& centre_G,
                       double radius) {
    addContactSphere(im, neutral, c, group, point_on_body, centre_G, radius);
  };
  const int heel = contactPoint(m, "heel_" + s), mtp1 = contactPoint(m, "mtp1_" + s),
            mtp5 = contactPoint(m, "mtp5_" + s), toe = contactPoint(m, "toe_tip_" + s);
  Eigen::Vector3d forward = at(toe) - at(heel);
  forward.z() = 0.0;
  const double foot_length = forward.norm();
  forward /= foot_length;
  const double r = c.sphere_radius_m * foot_length / 0.2607;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = at(mtp5) - at(mtp1);  // medial to lateral
  const Eigen::Vector3d mid_heel = at(heel) + r * forward;
  addSphere("foot_" + s, heel, mid_heel - 0.3 * across + r * up, r);
  addSphere("foot_" + s, heel, mid_heel + 0.3 * across + r * up, r);
  addSphere("foot_" + s, heel, at(mtp1) + r * up, r);
  addSphere("foot_" + s, heel, at(mtp5) + r * up, r);
  const Eigen::Vector3d mid_toe = at(toe) - r * forward;
  addSphere("foot_" + s, toe, mid_toe - 0.25 * across + r * up, r);
  addSphere("foot_" + s, toe, mid_toe + 0.25 * across + r * up, r);
}

/// The contact spheres of options.contact (feet, hands, knees, elbows), right side first.
void addContactSpheres(const AvatarSystem& avatar, AvatarSystem::Impl& im,
                       const SimTK::State& neutral) {
  const models::AvatarModel& m = avatar.model();
  const ContactOptions& c = avatar.options().contact;
  auto neutralPoint = [&](const std::string& name) { return contactPoint(m, name); };
  auto at = [&](int p) { return avatar.pointPosition(neutral, p); };
  auto addSphere = [&](const std::string& group, int point_on_body, const Eigen::Vector3d& centre_G,
                       double radius) {
    addContactSphere(im, neutral, c, group, point_on_body, centre_G, radius);
  };
  for (const char* side : {"r", "l"}) {
    const std::string s(side);
    if (c.feet) addFootSpheres(avatar, im, neutral, s);
    const double h = m.body().stature_m / 1.715;
    if (c.hands)
      addSphere("hand_" + s, neutralPoint("palm_" + s), at(neutralPoint("palm_" + s)), 0.02 * h);
    if (c.knees)
      addSphere("knee_" + s, neutralPoint("knee_" + s), at(neutralPoint("knee_" + s)), 0.05 * h);
    if (c.elbows)
      addSphere("elbow_" + s, neutralPoint("elbow_" + s), at(neutralPoint("elbow_" + s)), 0.04 * h);
  }
}

/// The joint actuators of every non-global DOF, limited by the strength model when
/// options.strength_limited.
void addActuators(const AvatarSystem& avatar, AvatarSystem::Impl& im) {
  const models::AvatarModel& m = avatar.model();
  const AvatarSystemOptions& options = avatar.options();
  const int n = m.numDofs();
  std::shared_ptr<models::JointStrength> strength;
  if (options.strength_limited) {
    strength = options.strength_file.empty()
                   ? std::make_shared<models::JointStrength>(m)
                   : std::make_shared<models::JointStrength>(m, options.strength_file);
  }
  std::vector<bool> actuated(n);
  for (int k = 0; k < n; ++k) actuated[k] = !avatar.isGlobalDof(k);
  im.actuators = new JointActuatorForce(avatar, strength, actuated, im.dof_u, im.dof_sign);
  im.actuator_force = SimTK::Force::Custom(im.forces, im.actuators).getForceIndex();
}

}  // namespace

void AvatarSystem::addForceElements() {
  Impl& im = *impl_;
  SimTK::State neutral = makeState();
  im.neutral_inertia = massMatrix(neutral).diagonal();
  if (options_.passive.enabled) addPassiveJoints(*this, im);
  addContactSpheres(*this, im, neutral);
  if (options_.actuators) addActuators(*this, im);
  im.external_loads = new ExternalLoadForce(im.matter);
  SimTK::Force::Custom(im.forces, im.external_loads);
  im.system.realizeTopology();
}

const Eigen::VectorXd& AvatarSystem::neutralJointInertia() const {
  return impl_->neutral_inertia;
}

double AvatarSystem::bodyWeight_N() const {
  return totalMass_kg() * kStandardGravity_m_s2;
}

bool AvatarSystem::hasActuators() const {
  return impl_->actuators != nullptr;
}

bool AvatarSystem::hasStrengthLimits() const {
  return impl_->actuators != nullptr && impl_->actuators->hasStrength();
}

void AvatarSystem::setController(std::shared_ptr<const Controller> controller) {
  if (!impl_->actuators)
    throw std::logic_error("AvatarSystem::setController: built without actuators");
  impl_->actuators->setController(std::move(controller));
}

models::JointStrength& AvatarSystem::updStrength() {
  if (!hasStrengthLimits())
    throw std::logic_error("AvatarSystem::updStrength: built without strength-limited actuators");
  return impl_->actuators->strength();
}

const models::JointStrength& AvatarSystem::strength() const {
  if (!hasStrengthLimits())
    throw std::logic_error("AvatarSystem::strength: built without strength-limited actuators");
  return impl_->actuators->strength();
}

AvatarSystem::ActuatorTorques AvatarSystem::actuatorTorques(const SimTK::State& state) const {
  if (!impl_->actuators)
    throw std::logic_error("AvatarSystem::actuatorTorques: built without actuators");
  ActuatorTorques t;
  impl_->actuators->evaluate(state, t.commanded, t.applied, t.min, t.max);
  return t;
}

bool AvatarSystem::hasExternalLoads() const {
  return impl_->external_loads->numLoads() > 0;
}

void AvatarSystem::setExternalLoads(const std::vector<ExternalLoad>& loads) {
  std::vector<ResolvedExternalLoad> resolved;
  for (const ExternalLoad& load : loads) {
    const int p = model_->findPoint(load.point);
    if (p < 0) throw std::invalid_argument("external load: unknown point '" + load.point + "'");
    resolved.push_back({load, impl_->mobods[impl_->point_body[p]], impl_->point_station_B[p]});
  }
  impl_->external_loads->setLoads(std::move(resolved));
  impl_->external_load_list = loads;
}

const std::vector<PassiveJoint>& AvatarSystem::passiveJoints() const {
  return impl_->passive_joints;
}

const std::vector<ExternalLoad>& AvatarSystem::externalLoads() const {
  return impl_->external_load_list;
}

std::vector<ContactSphereInfo> AvatarSystem::contactSpheres() const {
  std::vector<ContactSphereInfo> out;
  for (const ContactSphere& s : impl_->contact.spheres()) {
    const int frame = impl_->body_frame[s.body];
    out.push_back(
        {s.group, frame, Eigen::Vector3d(s.centre_B[0], s.centre_B[1], s.centre_B[2]), s.radius_m});
  }
  return out;
}

int AvatarSystem::numContactSpheres() const {
  return static_cast<int>(impl_->contact.spheres().size());
}

std::vector<ContactLoad> AvatarSystem::contactLoads(const SimTK::State& state) const {
  return impl_->contact.loads(state, impl_->system, impl_->forces, impl_->matter);
}

}  // namespace dhsim::engine
