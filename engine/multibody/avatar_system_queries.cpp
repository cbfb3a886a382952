// AvatarSystem's queries in DH coordinates: coordinates, kinematics, dynamics and energies
// (avatar_system.h).

#include "engine/multibody/avatar_system.h"

#include <algorithm>
#include <stdexcept>

#include "engine/multibody/avatar_system_impl.h"

namespace dhsim::engine {

void AvatarSystem::setQ(SimTK::State& state, const Eigen::VectorXd& q) const {
  if (q.size() != numDofs()) {
    throw std::invalid_argument("AvatarSystem::setQ: q has " + std::to_string(q.size()) +
                                " entries, the avatar " + std::to_string(numDofs()) + " DOFs");
  }
  double* Q = state.updQ().updContiguousScalarData();
  for (int k = 0; k < numDofs(); ++k) Q[impl_->dof_u[k]] = impl_->dof_sign[k] * q[k];
  impl_->system.realize(state, SimTK::Stage::Position);
}

void AvatarSystem::setU(SimTK::State& state, const Eigen::VectorXd& u) const {
  if (u.size() != numDofs()) {
    throw std::invalid_argument("AvatarSystem::setU: u has " + std::to_string(u.size()) +
                                " entries, the avatar " + std::to_string(numDofs()) + " DOFs");
  }
  double* U = state.updU().updContiguousScalarData();
  for (int k = 0; k < numDofs(); ++k) U[impl_->dof_u[k]] = impl_->dof_sign[k] * u[k];
  impl_->system.realize(state, SimTK::Stage::Velocity);
}

Eigen::VectorXd AvatarSystem::getQ(const SimTK::State& state) const {
  const double* Q = state.getQ().getContiguousScalarData();
  Eigen::VectorXd q(numDofs());
  for (int k = 0; k < numDofs(); ++k) q[k] = impl_->dof_sign[k] * Q[impl_->dof_u[k]];
  return q;
}

Eigen::VectorXd AvatarSystem::getU(const SimTK::State& state) const {
  const double* U = state.getU().getContiguousScalarData();
  Eigen::VectorXd u(numDofs());
  for (int k = 0; k < numDofs(); ++k) u[k] = impl_->dof_sign[k] * U[impl_->dof_u[k]];
  return u;
}

Eigen::VectorXd AvatarSystem::getUDot(const SimTK::State& state) const {
  impl_->realizeDynamics(state);
  impl_->system.realize(state, SimTK::Stage::Acceleration);
  const double* a = state.getUDot().getContiguousScalarData();
  Eigen::VectorXd udot(numDofs());
  for (int k = 0; k < numDofs(); ++k) udot[k] = impl_->dof_sign[k] * a[impl_->dof_u[k]];
  return udot;
}

double AvatarSystem::getQ(const SimTK::State& state, const std::string& dof) const {
  const int k = model_->dofIndex(dof);
  return impl_->dof_sign[k] * state.getQ()[impl_->dof_u[k]];
}

void AvatarSystem::setQ(SimTK::State& state, const std::string& dof, double value) const {
  const int k = model_->dofIndex(dof);
  state.updQ()[impl_->dof_u[k]] = impl_->dof_sign[k] * value;
  impl_->system.realize(state, SimTK::Stage::Position);
}

double AvatarSystem::getQ(const SimTK::State& state, int dof) const {
  return impl_->dof_sign[dof] * state.getQ().getContiguousScalarData()[impl_->dof_u[dof]];
}

double AvatarSystem::getU(const SimTK::State& state, int dof) const {
  return impl_->dof_sign[dof] * state.getU().getContiguousScalarData()[impl_->dof_u[dof]];
}

double AvatarSystem::getU(const SimTK::State& state, const std::string& dof) const {
  const int k = model_->dofIndex(dof);
  return impl_->dof_sign[k] * state.getU()[impl_->dof_u[k]];
}

void AvatarSystem::setU(SimTK::State& state, const std::string& dof, double value) const {
  const int k = model_->dofIndex(dof);
  state.updU()[impl_->dof_u[k]] = impl_->dof_sign[k] * value;
  impl_->system.realize(state, SimTK::Stage::Velocity);
}

Eigen::Vector3d AvatarSystem::pointPosition(const SimTK::State& state, int point) const {
  return toEigen(impl_->mobod(impl_->point_body.at(point))
                     .findStationLocationInGround(state, impl_->point_station_B[point]));
}

Eigen::Vector3d AvatarSystem::pointPosition(const SimTK::State& state,
                                            const std::string& point) const {
  const int p = model_->findPoint(point);
  if (p < 0)
    throw std::invalid_argument("point '" + point + "' is not on avatar " + model_->source());
  return pointPosition(state, p);
}

Eigen::Vector3d AvatarSystem::pointVelocity(const SimTK::State& state, int point) const {
  return toEigen(impl_->mobod(impl_->point_body.at(point))
                     .findStationVelocityInGround(state, impl_->point_station_B[point]));
}

Eigen::MatrixXd AvatarSystem::pointJacobian(const SimTK::State& state, int point) const {
  SimTK::Matrix js;
  impl_->matter.calcStationJacobian(state, impl_->mobods[impl_->point_body.at(point)],
                                    impl_->point_station_B[point], js);
  Eigen::MatrixXd j(3, numDofs());
  for (int k = 0; k < numDofs(); ++k)
    for (int r = 0; r < 3; ++r) j(r, k) = impl_->dof_sign[k] * js(r, impl_->dof_u[k]);
  return j;
}

Eigen::MatrixXd AvatarSystem::pointAngularJacobian(const SimTK::State& state, int point) const {
  SimTK::Matrix jf;  // 6 x nu: angular rows, then linear rows
  impl_->matter.calcFrameJacobian(state, impl_->mobods[impl_->point_body.at(point)],
                                  impl_->point_station_B[point], jf);
  Eigen::MatrixXd j(3, numDofs());
  for (int k = 0; k < numDofs(); ++k)
    for (int r = 0; r < 3; ++r) j(r, k) = impl_->dof_sign[k] * jf(r, impl_->dof_u[k]);
  return j;
}

Eigen::MatrixXd AvatarSystem::pointPositionCurvature(const SimTK::State& state, int point,
                                                     const Eigen::Vector3d& f_G) const {
  const int n = numDofs();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  if (f_G.isZero(0.0)) return h;
  const Eigen::MatrixXd j = pointJacobian(state, point);
  const Eigen::MatrixXd w = pointAngularJacobian(state, point);
  const int frame = model_->points().at(point).frame;
  std::vector<int> chain;  // the DOFs that move the point
  for (int k = 0; k < n; ++k) {
    if (model_->isAncestorOrSelf(model_->dofFrame(k), frame)) chain.push_back(k);
  }
  for (int a : chain) {
    const Eigen::Vector3d f_x_omega = f_G.cross(Eigen::Vector3d(w.col(a)));
    for (int b : chain) {
      if (!model_->isAncestorOrSelf(model_->dofFrame(a), model_->dofFrame(b))) continue;
      // f . (omega_a x J_b) = (f x omega_a) . J_b
      const double value = f_x_omega.dot(j.col(b));
      h(a, b) += value;
      if (a != b) h(b, a) += value;
    }
  }
  return h;
}

Eigen::Isometry3d AvatarSystem::framePose(const SimTK::State& state, int frame) const {
  const int body = impl_->frame_body.at(frame);
  if (body < 0) {
    throw std::invalid_argument("frame '" + model_->frames()[frame].name +
                                "' lies inside a merged joint; use Conversion::PerDof");
  }
  const SimTK::Transform& X_GB = impl_->mobod(body).getBodyTransform(state);
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) x.linear()(i, j) = X_GB.R()[i][j];
    x.translation()[i] = X_GB.p()[i];
  }
  return x * impl_->X_BF[frame];
}

Eigen::Vector3d AvatarSystem::centerOfMass(const SimTK::State& state) const {
  return toEigen(impl_->matter.calcSystemMassCenterLocationInGround(state));
}

Eigen::Vector3d AvatarSystem::centerOfMassVelocity(const SimTK::State& state) const {
  return toEigen(impl_->matter.calcSystemMassCenterVelocityInGround(state));
}

double AvatarSystem::totalMass_kg() const {
  return impl_->matter.calcSystemMass(impl_->system.getDefaultState());
}

Eigen::MatrixXd AvatarSystem::massMatrix(const SimTK::State& state) const {
  SimTK::Matrix mm;
  impl_->matter.calcM(state, mm);
  const int n = numDofs();
  if (!mm.hasContiguousData() || mm.nrow() != n)
    throw std::logic_error("AvatarSystem::massMatrix: layout");
  const Eigen::Map<const Eigen::MatrixXd> m_sb(mm.getContiguousScalarData(), n, n);  // column-major
  const Eigen::Map<const Eigen::VectorXd> sign(impl_->dof_sign.data(), n);
  Eigen::MatrixXd out = m_sb(impl_->dof_u, impl_->dof_u);
  out.array() *= (sign * sign.transpose()).array();
  return out;
}

namespace {

/// The system's own forces at Dynamics stage plus point loads, in Simbody's layout.
void gatherForces(const AvatarSystem::Impl& im, const SimTK::State& state,
                  const std::vector<PointForce>& loads, SimTK::Vector& mobility,
                  SimTK::Vector_<SimTK::SpatialVec>& body) {
  im.realizeDynamics(state);
  mobility = im.system.getMobilityForces(state, SimTK::Stage::Dynamics);
  body = im.system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
  for (const PointForce& load : loads) {
    const int b = im.point_body.at(load.point);
    im.mobod(b).applyForceToBodyPoint(state, im.point_station_B[load.point],
                                      toSimTK(load.force_G_N), body);
  }
}

}  // namespace

Eigen::VectorXd AvatarSystem::forwardDynamics(const SimTK::State& state, const Eigen::VectorXd& tau,
                                              const std::vector<PointForce>& loads) const {
  if (tau.size() != numDofs())
    throw std::invalid_argument("AvatarSystem::forwardDynamics: tau size");
  SimTK::Vector mobility;
  SimTK::Vector_<SimTK::SpatialVec> body;
  gatherForces(*impl_, state, loads, mobility, body);
  double* f = mobility.updContiguousScalarData();
  for (int k = 0; k < numDofs(); ++k) f[impl_->dof_u[k]] += impl_->dof_sign[k] * tau[k];
  SimTK::Vector udot;
  SimTK::Vector_<SimTK::SpatialVec> a_gb;
  impl_->matter.calcAcceleration(state, mobility, body, udot, a_gb);
  const double* a = udot.getContiguousScalarData();
  Eigen::VectorXd out(numDofs());
  for (int k = 0; k < numDofs(); ++k) out[k] = impl_->dof_sign[k] * a[impl_->dof_u[k]];
  return out;
}

Eigen::VectorXd AvatarSystem::inverseDynamics(const SimTK::State& state,
                                              const Eigen::VectorXd& udot,
                                              const std::vector<PointForce>& loads) const {
  if (udot.size() != numDofs())
    throw std::invalid_argument("AvatarSystem::inverseDynamics: udot size");
  SimTK::Vector known(state.getNU());
  double* known_data = known.updContiguousScalarData();
  for (int k = 0; k < numDofs(); ++k) known_data[impl_->dof_u[k]] = impl_->dof_sign[k] * udot[k];
  SimTK::Vector residual;
  if (loads.empty()) {  // the system's own forces, without copying them
    impl_->realizeDynamics(state);
    impl_->matter.calcResidualForceIgnoringConstraints(
        state, impl_->system.getMobilityForces(state, SimTK::Stage::Dynamics),
        impl_->system.getRigidBodyForces(state, SimTK::Stage::Dynamics), known, residual);
  } else {
    SimTK::Vector mobility;
    SimTK::Vector_<SimTK::SpatialVec> body;
    gatherForces(*impl_, state, loads, mobility, body);
    impl_->matter.calcResidualForceIgnoringConstraints(state, mobility, body, known, residual);
  }
  const double* r = residual.getContiguousScalarData();
  Eigen::VectorXd out(numDofs());
  for (int k = 0; k < numDofs(); ++k) out[k] = impl_->dof_sign[k] * r[impl_->dof_u[k]];
  return out;
}

double AvatarSystem::kineticEnergy(const SimTK::State& state) const {
  impl_->system.realize(state, SimTK::Stage::Velocity);
  return impl_->system.calcKineticEnergy(state);
}

double AvatarSystem::potentialEnergy(const SimTK::State& state) const {
  impl_->realizeDynamics(state);
  return impl_->system.calcPotentialEnergy(state);
}

}  // namespace dhsim::engine
