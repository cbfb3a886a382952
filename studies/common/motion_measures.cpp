#include "studies/common/motion_measures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/joint_metabolic_cost.h"
#include "physiology/motion_demand.h"
#include "physiology/person.h"

namespace dhsim::studies {

engine::Trajectory metabolicRate(const engine::AvatarSystem& avatar,
                                 const engine::OcpProblem& problem,
                                 const engine::Trajectory& solution) {
  engine::Trajectory out({"metabolic/mechanical_W", "metabolic/maintenance_W", "metabolic/basal_W",
                          "metabolic/total_W"});
  std::vector<int> tau, u;
  std::vector<models::JointMetabolicCost> cost;
  for (const std::string& name : problem.free_dofs) {
    if (avatar.isGlobalDof(avatar.model().dofIndex(name))) continue;
    tau.push_back(solution.findColumn("tau/" + name));
    u.push_back(solution.findColumn("u/" + name));
    if (tau.back() < 0 || u.back() < 0)
      throw std::invalid_argument("metabolicRate: the solution lacks tau/ or u/ of " + name);
    auto it = problem.maintenance_heat.find(name);
    cost.push_back(
        {problem.positive_work_efficiency, problem.negative_work_efficiency,
         it == problem.maintenance_heat.end() ? problem.default_maintenance_heat : it->second});
  }
  for (int row = 0; row < solution.numRows(); ++row) {
    double mechanical = 0.0, maintenance = 0.0;
    for (size_t i = 0; i < tau.size(); ++i) {
      const double torque = solution.value(row, tau[i]);
      mechanical += cost[i].workRate_W(torque, solution.value(row, u[i]));
      maintenance += cost[i].maintenanceRate_W(torque);
    }
    out.append(solution.time_s()[row],
               Eigen::Vector4d(mechanical, maintenance, problem.basal_rate_W,
                               mechanical + maintenance + problem.basal_rate_W));
  }
  return out;
}

double integrateTrapezoid(const engine::Trajectory& t, const std::string& column) {
  const int c = t.findColumn(column);
  if (c < 0) throw std::invalid_argument("integrateTrapezoid: no column " + column);
  double sum = 0.0;
  for (int i = 1; i < t.numRows(); ++i)
    sum += 0.5 * (t.value(i, c) + t.value(i - 1, c)) * (t.time_s()[i] - t.time_s()[i - 1]);
  return sum;
}

double basalRate_W(const models::AvatarModel& model, double age_years) {
  physiology::Person person;
  person.sex = model.body().sex;
  person.age_years = age_years;
  person.mass_kg = model.body().mass_kg;
  person.stature_m = model.body().stature_m;
  return physiology::basalMetabolicRate_W(person);
}

engine::Trajectory wholeBodyMotion(const models::AvatarModel& model,
                                   const Eigen::VectorXd& base_posture,
                                   const engine::Trajectory& motion) {
  std::vector<std::string> columns;
  std::vector<int> source;
  for (int k = 0; k < model.numDofs(); ++k) {
    const std::string name = model.frames()[model.dofFrame(k)].name;
    columns.push_back("q/" + name);
    source.push_back(motion.findColumn("q/" + name));
  }
  engine::Trajectory out(columns);
  for (int row = 0; row < motion.numRows(); ++row) {
    Eigen::VectorXd q = base_posture;
    for (int k = 0; k < model.numDofs(); ++k) {
      if (source[k] >= 0) q[k] = motion.value(row, source[k]);
    }
    out.append(motion.time_s()[row], q);
  }
  return out;
}

std::map<std::string, double> peakTorques(const engine::Trajectory& solution,
                                          const std::vector<std::string>& dofs) {
  std::map<std::string, double> peak;
  for (const std::string& name : dofs) {
    const int c = solution.findColumn("tau/" + name);
    if (c < 0) throw std::invalid_argument("peakTorques: no column tau/" + name);
    double m = 0.0;
    for (int i = 0; i < solution.numRows(); ++i) m = std::max(m, std::abs(solution.value(i, c)));
    peak[name] = m;
  }
  return peak;
}

}  // namespace dhsim::studies
