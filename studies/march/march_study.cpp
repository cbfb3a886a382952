#include "studies/march/march_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "models/field_range.h"
#include "models/joint_strength.h"
#include "physiology/metabolic_equations.h"
#include "physiology/muscle_pool_load.h"
#include "physiology/physiology_run.h"
#include "studies/common/solve_record.h"
#include "studies/gait/gait_analysis.h"
#include "studies/gait/gait_problem.h"

namespace dhsim::studies {
namespace {

using models::fixedText;

using physiology::JointGroup;
using physiology::kNumJointGroups;

constexpr double kMinute_s = 60.0;
/// Most gaits solved to choose a self-paced speed.
constexpr int kMaxSpeedTrials = 4;
/// Times closer than this are the same, s.
constexpr double kTimeEps_s = 1e-6;

std::string clock(double t_s) {
  char text[32];
  const int minutes = static_cast<int>(std::floor(t_s / 60.0 + 1e-9));
  std::snprintf(text, sizeof text, "%d:%02d h", minutes / 60, minutes % 60);
  return text;
}

/// The oxygen uptake, L/min, a self-paced segment aims at.
double targetVo2_L_min(const MarchPace& pace, const physiology::PhysiologyModel& model,
                       double vo2max_L_min) {
  if (pace.kind == MarchPace::Kind::Vo2maxFraction) return pace.vo2max_fraction * vo2max_L_min;
  // %HRR = 1.03 %VO2R + 1.5 (Swain et al. 1998), both in %.
  const double hrr_pct = 100.0 * (pace.heart_rate_bpm - model.restingHeartRate_bpm()) /
                         (model.maxHeartRate_bpm() - model.restingHeartRate_bpm());
  const double vo2r = std::clamp((hrr_pct - 1.5) / 1.03 / 100.0, 0.0, 1.0);
  const double rest = model.restingVo2_L_min();
  return rest + vo2r * (vo2max_L_min - rest);
}

/// The march's state and its steps.
class March {
 public:
  March(const MarchScenario& sc, GaitLibrary& library, const MarchOptions& options)
      : sc_(sc), library_(library), options_(options), run_(sc.person, physiologyOptions(sc)) {
    scale_.fill(1.0);
    environment_ = sc.environment;
    next_progress_s_ = options.progress_interval_s;
  }

  MarchResult simulate() {
    holdRest(false);
    record();
    for (segment_ = 0; segment_ < sc_.route.size() && !ended(); ++segment_) walkSegment();
    if (!ended()) end("route_completed");
    result_.completed = result_.end_reason == "route_completed";
    result_.physiology_steps = run_.steps();
    result_.gait_solves = solves_;
    result_.cache_hits = hits_;
    return std::move(result_);
  }

 private:
  static physiology::PhysiologyOptions physiologyOptions(const MarchScenario& sc) {
    physiology::PhysiologyOptions o;
    o.core_temp_limit_C = sc.limits.core_temp_C;
    o.mass_loss_limit_pct = sc.limits.body_mass_loss_pct;
    o.hr_max_margin_bpm = sc.limits.heart_rate_margin_bpm;
    return o;
  }

  bool ended() const { return !result_.end_reason.empty(); }

  void end(const std::string& reason, const std::string& detail = "") {
    if (ended()) return;
    result_.end_reason = reason;
    result_.end_s = t_s_;
    result_.end_distance_m = distance_m_;
    event("end", reason + (detail.empty() ? "" : ": " + detail));
    record();
  }

  void event(const std::string& name, const std::string& detail) {
    result_.events.push_back({name, t_s_, distance_m_, detail});
  }

  void progress(const std::string& line) {
    if (options_.progress) options_.progress(line);
  }

  physiology::Environment environmentNow() const {
    physiology::Environment e = environment_;
    if (walking_) {
      const MarchSegment& s = sc_.route[segment_];
      e.grade_pct = s.grade_pct;
      e.terrain_factor = pandolfTerrainFactor(s.terrain);
    }
    e.carried_load_kg = load_on_ ? sc_.load_kg : 0.0;
    return e;
  }

  /// Rest: sitting without the load (1 MET), or standing with it (Pandolf's standing term).
  void holdRest(bool load_on) {
    walking_ = false;
    load_on_ = load_on;
    physiology::DemandSample d;
    if (load_on && sc_.load_kg > 0.0) {
      d.kind = physiology::DemandKind::MetabolicRate;
      d.metabolic_rate_W =
          physiology::pandolfMetabolicRate_W(sc_.person.mass_kg, sc_.load_kg, 0.0, 0.0, 1.0);
    }
    run_.hold(d, environmentNow());
  }

  void holdWalking() {
    walking_ = true;
    load_on_ = true;
    const MarchGait& g = result_.gaits[static_cast<size_t>(gait_)];
    physiology::DemandSample d;
    d.kind = physiology::DemandKind::MetabolicRate;
    d.metabolic_rate_W = g.metabolic_rate_W;
    d.speed_m_s = g.scenario.speed_m_s;
    d.external_work_W = g.external_work_W;
    d.target_load = g.mean_load;
    d.rest_fraction = g.rest_fraction;
    run_.hold(d, environmentNow());
  }

  void record() {
    MarchSample s;
    s.t_s = t_s_;
    s.distance_m = distance_m_;
    s.walking = walking_;
    s.person = run_.sample();
    s.strength_scale.fill(1.0);
    if (walking_ && gait_ >= 0) {
      const MarchGait& g = result_.gaits[static_cast<size_t>(gait_)];
      s.speed_m_s = g.scenario.speed_m_s;
      s.grade_pct = g.scenario.grade_pct;
      s.gait = gait_;
      s.cadence_steps_min = g.cadence_steps_min;
      s.step_length_m = g.step_length_m;
      s.pandolf_rate_W = g.pandolf_rate_W;
      s.strength_scale = scale_;
    }
    if (!result_.samples.empty() && result_.samples.back().t_s == t_s_) {
      result_.samples.back() = s;
    } else {
      result_.samples.push_back(s);
    }
    recordPhysiology();
  }

  void recordPhysiology() {
    if (!result_.physiology.empty() && result_.physiology.back().t_s == t_s_) {
      result_.physiology.back() = run_.sample();
    } else {
      result_.physiology.push_back(run_.sample());
    }
  }

  static bool onGrid(double t_s, double step_s) {
    return std::fabs(t_s / step_s - std::round(t_s / step_s)) < kTimeEps_s;
  }

  /// The next time after t_s_ at which the physiology must stop: the next whole minute, drink,
  /// replace-losses check or weather change.
  double nextStop(double until_s) const {
    double next = std::min(
        until_s, (std::floor(t_s_ / kPhysiologySample_s + kTimeEps_s) + 1.0) * kPhysiologySample_s);
    if (drink_ < sc_.drinks.size()) next = std::min(next, sc_.drinks[drink_].time_s);
    if (sc_.replace_losses) next = std::min(next, replace_k_ * sc_.replace_losses->interval_s);
    if (change_ < sc_.environment_changes.size())
      next = std::min(next, sc_.environment_changes[change_].time_s);
    return std::max(next, t_s_);
  }

  /// Advances the physiology to until_s at the current speed, stopping at every whole minute (a
  /// sample), drink and weather change; returns false when the march ended on the way.
  bool advance(double until_s) {
    const double speed =
        walking_ ? result_.gaits[static_cast<size_t>(gait_)].scenario.speed_m_s : 0.0;
    while (t_s_ < until_s - kTimeEps_s && !ended()) {
      const double stop = nextStop(until_s);
      const double t0 = t_s_;
      // The march ends where a limit is entered (a held heart rate is checked minute by minute).
      const std::vector<physiology::PhysiologyEvent> entered = run_.advanceTo(
          stop, [](const physiology::PhysiologyEvent& e) { return e.name != "heart_rate_max"; });
      t_s_ = run_.time_s();
      distance_m_ += speed * (t_s_ - t0);
      for (const physiology::PhysiologyEvent& e : entered) {
        result_.events.push_back({e.name, e.t_s, distance_m_ - speed * (t_s_ - e.t_s), ""});
        if (e.name == "heart_rate_max") continue;  // ends the march only when held (below)
        if (e.name.rfind("task_failure_", 0) == 0) {
          end("strength_" + e.name.substr(13),
              "the mean load of the gait exceeds the group's residual capacity");
        } else {
          end(e.name);
        }
      }
      if (ended()) return false;
      bool restart = false;
      while (drink_ < sc_.drinks.size() && sc_.drinks[drink_].time_s <= t_s_ + kTimeEps_s) {
        drink(sc_.drinks[drink_].volume_L);
        ++drink_;
        restart = true;
      }
      if (sc_.replace_losses && t_s_ >= replace_k_ * sc_.replace_losses->interval_s - kTimeEps_s) {
        ++replace_k_;
        const double volume_L =
            std::clamp(run_.waterDeficit_L() - sc_.replace_losses->tolerated_deficit_L, 0.0,
                       sc_.replace_losses->max_volume_L);
        if (volume_L > 0.0) drink(volume_L);
      }
      while (change_ < sc_.environment_changes.size() &&
             sc_.environment_changes[change_].time_s <= t_s_ + kTimeEps_s) {
        environment_ = sc_.environment_changes[change_].environment;
        ++change_;
        restart = true;
      }
      if (restart) walking_ ? holdWalking() : holdRest(load_on_);
      if (onGrid(t_s_, kMinute_s)) {
        record();
        checkHeartRate();
      } else if (onGrid(t_s_, kPhysiologySample_s)) {
        recordPhysiology();
      }
      if (t_s_ >= next_progress_s_ - kTimeEps_s) {
        next_progress_s_ += options_.progress_interval_s;
        const physiology::TimelineSample p = run_.sample();
        progress(clock(t_s_) + ", " + fixedText(distance_m_ / 1000.0, 2) + " km, core " +
                 fixedText(p.core_temp_C, 2) + " C, HR " + fixedText(p.hr_bpm, 0) + " bpm, " +
                 std::to_string(solves_ + hits_) + " gaits");
      }
    }
    return !ended();
  }

  void drink(double volume_L) {
    run_.drink(volume_L);
    result_.drinks.push_back({t_s_, volume_L});
  }

  void checkHeartRate() {
    const double limit = run_.model().maxHeartRate_bpm() - sc_.limits.heart_rate_margin_bpm;
    if (run_.sample().hr_bpm < limit) {
      hr_high_since_s_ = -1.0;
      return;
    }
    if (hr_high_since_s_ < 0.0) hr_high_since_s_ = t_s_;
    if (t_s_ - hr_high_since_s_ >= sc_.limits.heart_rate_hold_s - kTimeEps_s)
      end("heart_rate_max", "within " + fixedText(sc_.limits.heart_rate_margin_bpm, 0) +
                                " bpm of the maximum for " +
                                fixedText(sc_.limits.heart_rate_hold_s / 60.0, 1) + " min");
  }

  void rest(double duration_s, bool load_off) {
    event("rest", fixedText(duration_s / 60.0, 1) + " min, load " + (load_off ? "off" : "on"));
    holdRest(!load_off);
    record();
    advance(t_s_ + duration_s);
    walked_since_rest_s_ = 0.0;
    need_gait_ = true;  // the walk resumes, its strength checked against the recovered capacity
  }

  /// The gait of the current segment at `speed` with the current scales, from the library.
  const MarchGait* gaitAt(double speed) {
    const GaitScenario g = marchGaitScenario(sc_, sc_.route[segment_], speed, scale_);
    const std::string key = gaitSolutionKey(g);
    if (const auto found = known_.find(key); found != known_.end())
      return found->second < 0 ? nullptr : &result_.gaits[static_cast<size_t>(found->second)];
    const engine::OcpSolution* warm =
        gait_ >= 0 ? &result_.gaits[static_cast<size_t>(gait_)].solution : nullptr;
    progress(clock(t_s_) + ", " + fixedText(distance_m_ / 1000.0, 2) + " km: gait at " +
             fixedText(speed, 2) + " m/s, " + fixedText(g.grade_pct, 1) + " %, strength " +
             scalesText() + " ...");
    LibraryGait found = library_.gait(g, warm);
    if (!found.rejected_entry.empty()) event("gait_library_entry_rejected", found.rejected_entry);
    if (found.cache_hit) {
      ++hits_;
    } else {
      ++solves_;
      result_.gait_solve_s += found.solution.wall_s;
    }
    if (!found.solution.success) {
      last_failure_ = found.solution.status;
      last_binding_ = found.solution.binding;
      event("gait_not_found", "at " + fixedText(speed, 2) + " m/s: " + found.solution.status);
      progress("  no gait: " + found.solution.status);
      known_[key] = -1;
      return nullptr;
    }
    MarchGait m = analyzeMarchGait(g, found.solution, sc_.strength_scale);
    m.cache_hit = found.cache_hit;
    m.warm_started = found.warm_started;
    m.rejected_entry = found.rejected_entry;
    m.first_used_s = t_s_;
    event("gait",
          fixedText(speed, 2) + " m/s, " + fixedText(m.cadence_steps_min, 1) + " steps/min, " +
              fixedText(m.metabolic_rate_W, 0) + " W");
    progress("  " + std::string(found.cache_hit ? "from the library" : "solved") + ": " +
             fixedText(m.cadence_steps_min, 1) + " steps/min, step " +
             fixedText(m.step_length_m, 2) + " m, " + fixedText(m.metabolic_rate_W, 0) +
             " W (Pandolf " + fixedText(m.pandolf_rate_W, 0) + " W), " +
             fixedText(found.solution.wall_s, 1) + " s");
    result_.gaits.push_back(std::move(m));
    known_[key] = static_cast<int>(result_.gaits.size()) - 1;
    return &result_.gaits.back();
  }

  std::string scalesText() const {
    std::string out;
    for (JointGroup g : {JointGroup::Hip, JointGroup::Knee, JointGroup::Ankle}) {
      out += (out.empty() ? "" : "/") + fixedText(scale_[static_cast<int>(g)], 2);
    }
    return out + " (hip/knee/ankle)";
  }

  double quantizedSpeed(double v) const {
    const double step = sc_.speed_step_m_s;
    return std::max(sc_.limits.min_speed_m_s, std::round(v / step) * step);
  }

  /// Chooses the gait for the current segment and strength: the asked speed, or for a
  /// self-paced segment the fastest multiple of the speed step whose gait costs at most the
  /// target (from Pandolf's equation's speed for the target, corrected by the solved gaits).
  /// Returns the gait index, or -1 (and ends the march) when none is feasible.
  int chooseGait() {
    const MarchSegment& seg = sc_.route[segment_];
    if (seg.pace.kind == MarchPace::Kind::Speed || seg.pace.kind == MarchPace::Kind::FinishTime) {
      const double v = seg.pace.kind == MarchPace::Kind::Speed
                           ? seg.pace.speed_m_s
                           : *seg.distance_m / seg.pace.finish_in_s;
      const MarchGait* g = gaitAt(v);
      if (!g) {
        endWithoutGait("at " + fixedText(v, 2) + " m/s");
        return -1;
      }
      return index(g);
    }
    const double vo2max = run_.model().seaLevelVo2max_L_min() *
                          physiology::altitudeVo2maxFactor(environment_.altitude_m);
    const double target_W = physiology::metabolicRateForOxygenUptake_W(
        targetVo2_L_min(seg.pace, run_.model(), vo2max), vo2max);
    auto equation = [&](double v) {
      return physiology::walkingMetabolicRate_W(sc_.person.mass_kg, sc_.load_kg, v, seg.grade_pct,
                                                pandolfTerrainFactor(seg.terrain));
    };
    // Start: the current speed when walking this segment already, else the equation's speed.
    double v;
    if (gait_ >= 0 && same_segment_) {
      v = result_.gaits[static_cast<size_t>(gait_)].scenario.speed_m_s;
    } else {
      double lo = sc_.limits.min_speed_m_s, hi = 2.5;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (equation(mid) > target_W ? hi : lo) = mid;
      }
      v = quantizedSpeed(lo);
    }
    // At a segment's start, from the equation's speed: one step faster while within the target,
    // or slower (by the equation's slope for the gait's excess cost) while above it. When the
    // strength changes within the segment, from the speed walked: kept while within the target,
    // one step slower at a time otherwise. At most kMaxSpeedTrials gaits either way.
    const bool resumed = gait_ >= 0 && same_segment_;
    const MarchGait* best = nullptr;
    std::map<double, bool> tried;  // speed -> within the target
    for (int attempt = 0; attempt < kMaxSpeedTrials; ++attempt) {
      const MarchGait* g = gaitAt(v);
      const bool within = g && g->metabolic_rate_W <= target_W;
      tried[v] = within;
      if (within && (!best || g->scenario.speed_m_s > best->scenario.speed_m_s)) best = g;
      if (v <= sc_.limits.min_speed_m_s + kTimeEps_s && !within) {
        // The slowest speed: walk it if there is a gait, above the target or not.
        if (!best && g) best = g;
        break;
      }
      double next;
      if (within) {
        if (resumed || tried.size() > 1) break;
        next = quantizedSpeed(v + sc_.speed_step_m_s);
        if (next > 2.5) break;
      } else if (g && !resumed) {
        const double slope = (equation(v + 0.01) - equation(v - 0.01)) / 0.02;
        next = quantizedSpeed(
            v - std::max(sc_.speed_step_m_s, (g->metabolic_rate_W - target_W) / slope));
      } else {
        if (best) break;
        next = quantizedSpeed(v - sc_.speed_step_m_s);
      }
      if (tried.count(next)) break;
      v = next;
    }
    if (!best) {
      endWithoutGait("at " + fixedText(sc_.limits.min_speed_m_s, 2) + " m/s or faster");
      return -1;
    }
    return index(best);
  }

  /// No gait: Ipopt found the problem infeasible (from the built-in guess), ending the march by
  /// the joint group whose strength bound ("strength_<group>"), or "gait_infeasible" when another
  /// constraint did, with that constraint in words; or the solve failed otherwise
  /// ("gait_not_solved", Ipopt's status: not a finding about the person).
  void endWithoutGait(const std::string& where) {
    if (engine::isInfeasibleStatus(last_failure_)) {
      const std::optional<JointGroup> group = bindingJointGroup(last_binding_);
      end(group ? "strength_" + std::string(physiology::toString(*group)) : "gait_infeasible",
          "no gait " + where + " within strength " + scalesText() + ": " +
              last_binding_.description);
    } else {
      end("gait_not_solved", "no gait " + where + ": Ipopt " + last_failure_);
    }
  }

  int index(const MarchGait* g) const { return static_cast<int>(g - result_.gaits.data()); }

  void walkSegment() {
    const MarchSegment& seg = sc_.route[segment_];
    same_segment_ = false;
    double remaining = seg.distance_m ? *seg.distance_m : *seg.duration_s;
    need_gait_ = true;
    while (remaining > 1e-6 && !ended()) {
      // A rest due now?
      if (sc_.periodic_rests &&
          walked_since_rest_s_ >= sc_.periodic_rests->every_walking_s - kTimeEps_s) {
        rest(sc_.periodic_rests->duration_s, sc_.periodic_rests->load_off);
        continue;
      }
      if (rest_ < sc_.rests.size() && t_s_ >= sc_.rests[rest_].at_s - kTimeEps_s) {
        rest(sc_.rests[rest_].duration_s, sc_.rests[rest_].load_off);
        ++rest_;
        continue;
      }
      if (need_gait_) {
        // The strength the gait is solved with follows the residual capacity when they have
        // drifted apart by more than the threshold (fatigue, or recovery in a rest).
        bool rescale = false;
        for (int k = 0; k < kNumJointGroups; ++k)
          rescale = rescale || std::fabs(capacity(k) - scale_[k]) > sc_.resolve_capacity_drop;
        if (rescale) {
          for (int k = 0; k < kNumJointGroups; ++k)
            scale_[k] = quantizedStrengthScale(capacity(k), sc_.resolve_capacity_drop);
          event("strength_scaled", scalesText());
        }
        if (rescale || gait_ < 0 || !same_segment_) {
          const int chosen = chooseGait();
          if (chosen < 0) return;
          gait_ = chosen;
        }
        holdWalking();
        record();
        need_gait_ = false;
        same_segment_ = true;
      }
      const double speed = result_.gaits[static_cast<size_t>(gait_)].scenario.speed_m_s;
      double dt = seg.distance_m ? remaining / speed : remaining;
      if (sc_.periodic_rests)
        dt = std::min(dt, sc_.periodic_rests->every_walking_s - walked_since_rest_s_);
      if (rest_ < sc_.rests.size()) dt = std::min(dt, sc_.rests[rest_].at_s - t_s_);
      // The capacity is checked every whole minute of walking.
      dt = std::min(dt, (std::floor(t_s_ / kMinute_s + kTimeEps_s) + 1.0) * kMinute_s - t_s_);
      const double t0 = t_s_;
      advance(t_s_ + dt);
      const double walked = t_s_ - t0;
      walked_since_rest_s_ += walked;
      remaining -= seg.distance_m ? speed * walked : walked;
      if (ended()) return;
      // Fatigue: re-solve the gait when a group has weakened enough.
      for (int k = 0; k < kNumJointGroups; ++k)
        need_gait_ = need_gait_ || scale_[k] - capacity(k) > sc_.resolve_capacity_drop;
    }
  }

  double capacity(int group) const {
    return run_.residualCapacity(physiology::kAllJointGroups[static_cast<size_t>(group)]);
  }

  const MarchScenario& sc_;
  GaitLibrary& library_;
  MarchOptions options_;
  physiology::PhysiologyRun run_;
  MarchResult result_;
  physiology::Environment environment_;
  GroupValues scale_{};
  std::map<std::string, int> known_;  ///< gait key -> index into result_.gaits (-1 infeasible)
  double t_s_ = 0.0;
  double distance_m_ = 0.0;
  double walked_since_rest_s_ = 0.0;
  double hr_high_since_s_ = -1.0;
  double next_progress_s_ = 0.0;
  size_t segment_ = 0;
  size_t drink_ = 0;
  size_t rest_ = 0;
  size_t change_ = 0;
  double replace_k_ = 1.0;
  std::string last_failure_;  ///< Ipopt's status of the last failed gait solve
  engine::BindingConstraint last_binding_;  ///< and the constraint it could least meet
  int gait_ = -1;
  int solves_ = 0;
  int hits_ = 0;
  bool walking_ = false;
  bool load_on_ = false;
  bool need_gait_ = true;
  bool same_segment_ = false;
};

}  // namespace

GaitScenario marchGaitScenario(const MarchScenario& sc, const MarchSegment& segment,
                               double speed_m_s, const GroupValues& strength_scale) {
  GaitScenario g = sc.gait;
  g.source = sc.source;
  g.name = sc.name + " gait";
  g.avatar.body = models::BodyDimensions{sc.person.sex, sc.person.stature_m, sc.person.mass_kg};
  g.age_years = sc.person.age_years;
  g.speed_m_s = speed_m_s;
  g.grade_pct = segment.grade_pct;
  g.terrain = segment.terrain;
  g.contact = terrainContact(segment.terrain);
  g.load_kg = sc.load_kg;
  g.load_placement = sc.load_placement;
  g.strength_scale.clear();
  for (int k = 0; k < physiology::kNumJointGroups; ++k) {
    const double scale = sc.strength_scale * strength_scale[k];
    if (scale != 1.0)
      g.strength_scale[physiology::toString(physiology::kAllJointGroups[k])] = scale;
  }
  return g;
}

MarchGait analyzeMarchGait(const GaitScenario& sc, const engine::OcpSolution& solution,
                           double person_strength_scale) {
  MarchGait m;
  m.scenario = sc;
  m.solution = solution;
  GaitSetup setup = buildGait(sc);
  m.stride = wholeStride(setup, solution.trajectory);
  const engine::Trajectory reactions = groundReactions(setup, m.stride);
  const GaitMeasures measures = measureGait(setup, m.stride, reactions);
  m.metabolic_rate_W = measures.metabolic_rate_W_kg * setup.body_mass_kg;
  m.pandolf_rate_W = physiology::walkingMetabolicRate_W(
      setup.body_mass_kg, sc.load_kg, sc.speed_m_s, sc.grade_pct, pandolfTerrainFactor(sc.terrain));
  const double incline = std::atan(sc.grade_pct / 100.0);
  m.external_work_W =
      std::max(0.0, (setup.body_mass_kg + sc.load_kg) * engine::kStandardGravity_m_s2 *
                        sc.speed_m_s * std::sin(incline));
  m.cadence_steps_min = measures.cadence_steps_min;
  m.step_length_m = 0.5 * measures.stride_length_m;
  m.stride_time_s = measures.stride_time_s;
  m.stance_pct = measures.stance_pct;
  m.flight_pct = measures.flight_pct;

  // Loads against the person's unfatigued strength. Each DOF's agonists of positive and of
  // negative torque are muscle pools of their own (the three-compartment parameters come from
  // contractions in one direction); a pool rests while its DOF's torque has the other sign. A
  // joint group's fatigue is that of its most strained pool: the highest steady-state ratio
  // F TL / (R (1 + (r - 1) rest)) of the cycle's mean load TL and rest fraction.
  auto fresh = std::make_shared<models::JointStrength>(setup.avatar->strength());
  fresh->setScaleAll(person_strength_scale);
  const models::AvatarModel& model = setup.avatar->model();
  const std::vector<double>& time = m.stride.time_s();
  const double T = time.back() - time.front();
  GroupValues strain{};
  for (const std::string& name : setup.problem.free_dofs) {
    const int k = model.dofIndex(name);
    const std::optional<JointGroup> group = physiology::jointGroupOfDof(name);
    if (setup.avatar->isGlobalDof(k) || !group) continue;
    const int g = static_cast<int>(*group);
    const physiology::FatigueParameters fp = physiology::fatigueParameters(*group);
    const int q = m.stride.findColumn("q/" + name), u = m.stride.findColumn("u/" + name),
              tau = m.stride.findColumn("tau/" + name);
    for (const double sign : {1.0, -1.0}) {
      std::vector<double> load(time.size()), torque(time.size());
      for (size_t r = 0; r < time.size(); ++r) {
        const int row = static_cast<int>(r);
        torque[r] = sign * m.stride.value(row, tau);
        load[r] = physiology::poolLoad(*fresh, k, m.stride.value(row, q), m.stride.value(row, u),
                                       m.stride.value(row, tau), sign > 0.0 ? 1 : -1);
      }
      double mean = 0.0, active_s = 0.0, peak = 0.0;
      for (size_t r = 0; r < time.size(); ++r) {
        peak = std::max(peak, load[r]);
        if (r == 0) continue;
        const double dt = time[r] - time[r - 1];
        mean += 0.5 * dt * (load[r] + load[r - 1]) / T;
        // The time the torque has this sign, the torque linear between the samples.
        const double a = torque[r - 1], b = torque[r];
        if (a > 0.0 && b > 0.0) {
          active_s += dt;
        } else if (a > 0.0 || b > 0.0) {
          active_s += dt * std::max(a, b) / (std::fabs(a) + std::fabs(b));
        }
      }
      const double rest = std::clamp(1.0 - active_s / T, 0.0, 1.0);
      const double pool_strain = fp.fatigue_1_s * mean /
                                 (fp.recovery_1_s * (1.0 + (fp.rest_recovery_factor - 1.0) * rest));
      m.peak_load[g] = std::max(m.peak_load[g], peak);
      if (pool_strain > strain[g]) {
        strain[g] = pool_strain;
        m.mean_load[g] = mean;
        m.rest_fraction[g] = rest;
      }
    }
  }
  return m;
}

MarchResult simulateMarch(const MarchScenario& sc, GaitLibrary& library,
                          const MarchOptions& options) {
  checkMarchScenario(sc);
  March march(sc, library, options);
  return march.simulate();
}

}  // namespace dhsim::studies
