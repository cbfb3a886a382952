#include "studies/gait/gait_analysis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/multibody/multibody_twin.h"
#include "physiology/metabolic_equations.h"
#include "studies/common/motion_measures.h"

namespace dhsim::studies {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
const char* const kFeet[] = {"foot_r", "foot_l"};

struct FullState {
  Eigen::VectorXd q, u;
};

FullState fullState(const GaitSetup& setup, const engine::Trajectory& motion, int row) {
  const models::AvatarModel& m = setup.avatar->model();
  FullState s{setup.standing_posture, Eigen::VectorXd::Zero(m.numDofs())};
  for (const std::string& name : setup.problem.free_dofs) {
    const int k = m.dofIndex(name);
    s.q[k] = motion.value(row, motion.findColumn("q/" + name));
    s.u[k] = motion.value(row, motion.findColumn("u/" + name));
  }
  return s;
}

}  // namespace

engine::Trajectory groundReactions(const GaitSetup& setup, const engine::Trajectory& motion) {
  std::vector<std::string> columns;
  for (const char* foot : kFeet) {
    for (const char* c :
         {"force_x_N", "force_y_N", "force_z_N", "cop_x_m", "cop_y_m", "free_moment_Nm"})
      columns.push_back(std::string(foot) + "/" + c);
  }
  engine::Trajectory out(columns);
  const engine::MultibodyTwin twin(*setup.avatar);
  for (int row = 0; row < motion.numRows(); ++row) {
    const FullState s = fullState(setup, motion, row);
    Eigen::VectorXd values = Eigen::VectorXd::Zero(12);
    for (const engine::ContactLoad& load : twin.contactLoads(s.q, s.u)) {
      const int f = load.group == "foot_r" ? 0 : load.group == "foot_l" ? 1 : -1;
      if (f < 0) continue;
      const Eigen::Vector3d& F = load.force_G_N;
      const Eigen::Vector3d cop(load.cop_G_m.x(), load.cop_G_m.y(), 0.0);
      values.segment<3>(6 * f) = F;
      values[6 * f + 3] = cop.x();
      values[6 * f + 4] = cop.y();
      values[6 * f + 5] = load.moment_G_Nm.z() - cop.cross(F).z();
    }
    out.append(motion.time_s()[row], values);
  }
  return out;
}

double integrateEquallySpaced(const engine::Trajectory& t, const std::string& column) {
  const int c = t.findColumn(column);
  if (c < 0) throw std::invalid_argument("integrateEquallySpaced: no column " + column);
  const int intervals = t.numRows() - 1;
  if (intervals < 2 || intervals % 2 != 0) return integrateTrapezoid(t, column);
  const double h = t.duration_s() / intervals;
  double sum = t.value(0, c) + t.value(intervals, c);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * t.value(i, c);
  return sum * h / 3.0;
}

GaitMeasures measureGait(const GaitSetup& setup, const engine::Trajectory& stride,
                         const engine::Trajectory& reactions) {
  const GaitScenario& sc = setup.scenario;
  const engine::AvatarSystem& avatar = *setup.avatar;
  const models::AvatarModel& m = avatar.model();
  const double g = engine::kStandardGravity_m_s2, body_weight = setup.body_mass_kg * g;
  GaitMeasures r;
  const int rows = stride.numRows();
  const double T = stride.duration_s();
  r.stride_time_s = T;
  r.cadence_steps_min = 120.0 / T;
  const int tx = stride.findColumn("q/pelvis_tx");
  r.stride_length_m = stride.value(rows - 1, tx) - stride.value(0, tx);

  // Stance, double support, step width, force peaks.
  const int fz[2] = {reactions.findColumn("foot_r/force_z_N"),
                     reactions.findColumn("foot_l/force_z_N")};
  const int fx[2] = {reactions.findColumn("foot_r/force_x_N"),
                     reactions.findColumn("foot_l/force_x_N")};
  const int cop_y[2] = {reactions.findColumn("foot_r/cop_y_m"),
                        reactions.findColumn("foot_l/cop_y_m")};
  double stance = 0.0, both = 0.0, neither = 0.0, y_sum[2] = {0.0, 0.0}, w_sum[2] = {0.0, 0.0};
  std::vector<int> stance_rows;
  for (int i = 0; i < rows; ++i) {
    const double dt = (i > 0 ? 0.5 * (stride.time_s()[i] - stride.time_s()[i - 1]) : 0.0) +
                      (i + 1 < rows ? 0.5 * (stride.time_s()[i + 1] - stride.time_s()[i]) : 0.0);
    const bool on[2] = {reactions.value(i, fz[0]) > kStanceThreshold_N,
                        reactions.value(i, fz[1]) > kStanceThreshold_N};
    if (on[0]) {
      stance += dt;
      stance_rows.push_back(i);
    }
    if (on[0] && on[1]) both += dt;
    if (!on[0] && !on[1]) neither += dt;
    for (int f = 0; f < 2; ++f) {
      r.peak_ap_grf_bw =
          std::max(r.peak_ap_grf_bw, std::abs(reactions.value(i, fx[f])) / body_weight);
      if (!on[f]) continue;
      y_sum[f] += reactions.value(i, fz[f]) * dt * reactions.value(i, cop_y[f]);
      w_sum[f] += reactions.value(i, fz[f]) * dt;
    }
  }
  r.stance_pct = 100.0 * stance / T;
  r.double_support_pct = 100.0 * both / T;
  r.flight_pct = 100.0 * neither / T;
  if (w_sum[0] > 0.0 && w_sum[1] > 0.0)
    r.step_width_m = std::abs(y_sum[1] / w_sum[1] - y_sum[0] / w_sum[0]);
  // The right foot's stance, in stride order from its first row (it may wrap around the end).
  if (!stance_rows.empty()) {
    int start = 0;
    for (size_t k = 0; k < stance_rows.size(); ++k) {
      const int prev = (stance_rows[k] - 1 + rows) % rows;
      if (std::find(stance_rows.begin(), stance_rows.end(), prev) == stance_rows.end()) {
        start = static_cast<int>(k);
        break;
      }
    }
    std::vector<int> ordered(stance_rows.begin() + start, stance_rows.end());
    ordered.insert(ordered.end(), stance_rows.begin(), stance_rows.begin() + start);
    const size_t half = ordered.size() / 2;
    for (size_t k = 0; k < ordered.size(); ++k) {
      double& peak = k < half ? r.peak_vgrf_first_bw : r.peak_vgrf_second_bw;
      peak = std::max(peak, reactions.value(ordered[k], fz[0]) / body_weight);
    }
  }
  const double incline = std::atan(sc.grade_pct / 100.0);
  r.weight_impulse_Ns = avatar.bodyWeight_N() * std::cos(incline) * T;
  r.normal_impulse_Ns = integrateEquallySpaced(reactions, "foot_r/force_z_N") +
                        integrateEquallySpaced(reactions, "foot_l/force_z_N");

  // Metabolic and mechanical.
  const engine::Trajectory metabolic = metabolicRate(*setup.avatar, setup.problem, stride);
  r.metabolic_rate_W_kg =
      integrateEquallySpaced(metabolic, "metabolic/total_W") / T / setup.body_mass_kg;
  r.cost_of_transport_J_kg_m = r.metabolic_rate_W_kg * T / r.stride_length_m;
  r.mechanical_power_W = integrateEquallySpaced(metabolic, "metabolic/mechanical_W") / T;
  r.pandolf_terrain_factor = pandolfTerrainFactor(sc.terrain);
  r.pandolf_rate_W_kg =
      physiology::walkingMetabolicRate_W(setup.body_mass_kg, sc.load_kg, sc.speed_m_s, sc.grade_pct,
                                         r.pandolf_terrain_factor) /
      setup.body_mass_kg;
  std::vector<std::string> actuated;
  for (const std::string& name : setup.problem.free_dofs) {
    if (!avatar.isGlobalDof(m.dofIndex(name))) actuated.push_back(name);
  }
  r.peak_joint_torque_Nm = peakTorques(stride, actuated);
  for (const std::string& name : setup.problem.free_dofs) {
    if (!avatar.isGlobalDof(m.dofIndex(name))) continue;
    const int c = stride.findColumn("tau/" + name);
    for (int i = 0; i < rows; ++i)
      r.max_residual = std::max(r.max_residual, std::abs(stride.value(i, c)));
  }

  // Trunk lean: hip point to suprasternale, from vertical, forward positive.
  const int hip = m.findPoint("hip_point"), sternum = m.findPoint("suprasternale");
  double lean = 0.0;
  for (int i = 0; i < rows; ++i) {
    const FullState s = fullState(setup, stride, i);
    auto at = [&](int p) {
      return Eigen::Vector3d(m.framePose(s.q, m.points()[p].frame) * m.points()[p].position_m);
    };
    const Eigen::Vector3d d = at(sternum) - at(hip);
    lean += std::atan2(d.x(), d.z()) * kRadToDeg;
  }
  r.trunk_lean_deg = lean / rows;
  return r;
}

nlohmann::json gaitMeasuresJson(const GaitMeasures& m) {
  nlohmann::json j;
  j["stride_time_s"] = m.stride_time_s;
  j["cadence_steps_min"] = m.cadence_steps_min;
  j["stride_length_m"] = m.stride_length_m;
  j["step_width_m"] = m.step_width_m;
  j["stance_pct"] = m.stance_pct;
  j["double_support_pct"] = m.double_support_pct;
  j["flight_pct"] = m.flight_pct;
  j["peak_vgrf_bw"] = {m.peak_vgrf_first_bw, m.peak_vgrf_second_bw};
  j["peak_ap_grf_bw"] = m.peak_ap_grf_bw;
  j["metabolic_rate_W_kg"] = m.metabolic_rate_W_kg;
  j["pandolf_rate_W_kg"] = m.pandolf_rate_W_kg ? nlohmann::json(*m.pandolf_rate_W_kg) : nullptr;
  j["pandolf_terrain_factor"] = m.pandolf_terrain_factor;
  j["cost_of_transport_J_kg_m"] = m.cost_of_transport_J_kg_m;
  j["mechanical_power_W"] = m.mechanical_power_W;
  j["peak_joint_torque_Nm"] = m.peak_joint_torque_Nm;
  j["trunk_lean_deg"] = m.trunk_lean_deg;
  j["max_residual"] = m.max_residual;
  j["normal_impulse_Ns"] = m.normal_impulse_Ns;
  j["weight_impulse_Ns"] = m.weight_impulse_Ns;
  // How well the stride carries the body: over a periodic stride the normal impulse equals the
  // weight's, so its miss is the mesh's (the heel strike resolved or not), %.
  j["impulse_error_pct"] =
      m.weight_impulse_Ns > 0.0 ? 100.0 * (m.normal_impulse_Ns / m.weight_impulse_Ns - 1.0) : 0.0;
  return j;
}

}  // namespace dhsim::studies
