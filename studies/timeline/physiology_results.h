#pragma once
// The physiology timeline as a results file and plots, for every study that follows a person's
// physiology (dhsim physiology, dhsim march).

#include <string>
#include <vector>

#include "engine/simulation/trajectory.h"
#include "physiology/physiology_simulation.h"
#include "studies/common/result_folder.h"

namespace dhsim::studies {

/// Joules per kilocalorie (thermochemical).
constexpr double kJoulesPerKcal = 4184.0;

/// The columns of physiologyTimeline(): vo2_L_min, vo2_demand_L_min, hr_bpm, core_temp_C,
/// skin_temp_C, sweat_rate_L_h, respiratory_water_rate_L_h, water_deficit_L, body_mass_loss_pct,
/// energy_kJ, metabolic_rate_W, demand_metabolic_rate_W, psi, then residual_capacity_<group> of
/// every joint group.
std::vector<std::string> physiologyTimelineColumns();

/// One row per sample (a sample at the time of the row before it is left out).
engine::Trajectory physiologyTimeline(const std::vector<physiology::TimelineSample>& samples);

/// The values of column `name` of `t`.
std::vector<double> timelineColumn(const engine::Trajectory& t, const std::string& name);

/// One PNG per quantity in `folder` under `prefix` ("" or a subfolder with its slash) (vo2,
/// heart_rate, temperature, sweat_rate, water_deficit, energy, psi, residual_capacity); the time
/// axis in hours from 2 h on, in minutes from 10 min on.
void writePhysiologyPlots(const engine::Trajectory& t, ResultFolder& folder,
                          const std::string& prefix = "");

}  // namespace dhsim::studies
