#include "studies/fitness_test/two_mile_run_event.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "engine/optimal_control/ipopt_solver.h"
#include "models/field_range.h"
#include "physiology/metabolic_equations.h"
#include "physiology/physiology_run.h"
#include "physiology/race_pace.h"
#include "studies/common/solve_record.h"

namespace dhsim::studies {
namespace {

using models::fixedText;

using physiology::JointGroup;
using physiology::kNumJointGroups;

/// A joint group whose residual capacity falls by more than this over the run has its gait solved
/// again at the strength left (as the march re-solves; strengths are multiples of it).
constexpr double kCapacityDrop = 0.05;

/// The fastest candidate solved from the built-in guess instead of a slower neighbour, m/s.
constexpr double kColdStartSpeed_m_s = 3.0;

/// The gait search and the run it leads to.
class TwoMileRun {
 public:
  TwoMileRun(const FitnessPerson& person, GaitLibrary& library, const TwoMileRunOptions& o)
      : person_(person), library_(library), o_(o), phys_person_(physiologyPerson(person)) {
    const physiology::PhysiologyModel model(phys_person_, physiology::PhysiologyOptions{});
    vo2max_L_min_ =
        model.seaLevelVo2max_L_min() * physiology::altitudeVo2maxFactor(o.environment.altitude_m);
    out_.vo2max_ml_kg_min = 1000.0 * vo2max_L_min_ / person.body.mass_kg;
  }

  TwoMileRunPrediction predict() {
    const int lowest = candidate(o_.min_speed_m_s, true), highest = candidate(o_.max_speed_m_s);
    const double daniels = physiology::evenRacePace_m_s(o_.distance_m, out_.vo2max_ml_kg_min,
                                                        physiology::danielsRunningVo2_ml_kg_min,
                                                        o_.min_speed_m_s, o_.max_speed_m_s);
    // From the built-in (walking) guess the solve finds running up to about 3 m/s; faster gaits
    // are reached by continuation from slower ones.
    int k = std::clamp(candidate(std::min(daniels, kColdStartSpeed_m_s)), lowest, highest);
    bool capped = false;  // a faster candidate has no gait within strength
    const RunningGait* g = gaitAt(k, nullptr);
    // Infeasible within strength: slower candidates, each from the built-in guess.
    while (!g && last_infeasible_ && k > lowest) {
      capped = true;
      g = gaitAt(--k, nullptr);
    }
    if (!g) throw noGait(k, "from the built-in guess");
    int below = -1, above = -1;  // the candidates around the pace
    if (g->within_sustainable) {
      below = k;
      // Faster until the cost exceeds the sustainable uptake, or no faster gait exists.
      for (int next = k + 1; !capped && next <= highest; ++next) {
        g = gaitAt(next, g);
        if (!g) {
          if (!last_infeasible_) throw noGait(next, "a faster candidate");
          capped = true;
        } else if (g->within_sustainable) {
          below = next;
        } else {
          above = next;
          break;
        }
      }
    } else {
      above = k;
      for (int next = k - 1; next >= lowest; --next) {
        g = gaitAt(next, g);
        if (!g) throw noGait(next, "a slower candidate");
        if (g->within_sustainable) {
          below = next;
          break;
        }
        above = next;
      }
      if (below < 0)
        throw std::runtime_error(
            "two_mile_run: even " + fixedText(speedOf(lowest), 2) + " m/s costs more than VO2max " +
            fixedText(out_.vo2max_ml_kg_min, 1) + " mL/(kg min) sustains over 2 miles");
    }

    const RunningGait& lo = out_.gaits[solved_.at(below)];
    const double v0 = lo.gait.scenario.speed_m_s;
    if (above >= 0) {
      const RunningGait& hi = out_.gaits[solved_.at(above)];
      const double v1 = hi.gait.scenario.speed_m_s;
      const double r0 = lo.gait.metabolic_rate_W, r1 = hi.gait.metabolic_rate_W;
      rate_of_speed_ = [=](double v) { return r0 + (r1 - r0) * (v - v0) / (v1 - v0); };
      auto cost = [&](double v) { return vo2_ml_kg_min(rate_of_speed_(v)); };
      out_.speed_m_s =
          physiology::evenRacePace_m_s(o_.distance_m, out_.vo2max_ml_kg_min, cost, v0, v1);
      out_.limiting_factor = "vo2max";
      out_.race_gait =
          static_cast<int>(solved_.at(out_.speed_m_s - v0 < 0.5 * (v1 - v0) ? below : above));
    } else {
      // No faster gait within strength, or the fastest candidate: the fastest found is the pace.
      const double r0 = lo.gait.metabolic_rate_W;
      rate_of_speed_ = [=](double v) { return r0 * v / v0; };  // its cost per metre held
      out_.speed_m_s = v0;
      out_.race_gait = static_cast<int>(solved_.at(below));
      out_.limiting_factor = capped ? "strength_" + cappingGroup(lo.gait) : "max_speed";
    }
    followPhysiology(below);
    if (o_.replay_strides > 0) replay();
    return std::move(out_);
  }

 private:
  int candidate(double v, bool up = false) const {
    const double k = v / o_.speed_step_m_s;
    return static_cast<int>(up ? std::ceil(k - 1e-9) : std::floor(k + 1e-9));
  }
  double speedOf(int k) const { return std::round(k * o_.speed_step_m_s * 1e9) / 1e9; }

  std::runtime_error noGait(int k, const std::string& which) const {
    return std::runtime_error("two_mile_run: no gait at " + fixedText(speedOf(k), 2) + " m/s (" +
                              which + "): Ipopt " + last_status_);
  }

  /// The gait at candidate k (solved once), or null when none was found (last_status_ says why).
  const RunningGait* gaitAt(int k, const RunningGait* neighbour) {
    if (solved_.count(k)) return &out_.gaits[solved_[k]];
    const double v = speedOf(k);
    GroupValues fresh;
    fresh.fill(1.0);
    const GaitScenario sc = runningGaitScenario(person_, o_, v, fresh);
    if (o_.progress) o_.progress("two_mile_run: running gait at " + fixedText(v, 2) + " m/s");
    const LibraryGait found = library_.gait(sc, neighbour ? &neighbour->gait.solution : nullptr);
    if (!found.solution.success) {
      last_status_ = found.solution.status;
      last_infeasible_ = engine::isInfeasibleStatus(last_status_);
      last_binding_ = found.solution.binding;
      out_.unsolved.push_back(fixedText(v, 2) + " m/s: " + last_status_);
      if (o_.progress) o_.progress("two_mile_run:   no gait: Ipopt " + last_status_);
      return nullptr;
    }
    RunningGait g;
    g.gait = analyzeMarchGait(sc, found.solution, person_.strength_scale);
    g.vo2_ml_kg_min = vo2_ml_kg_min(g.gait.metabolic_rate_W);
    g.within_sustainable =
        g.vo2_ml_kg_min <=
        physiology::sustainableVo2maxFraction(o_.distance_m / v) * out_.vo2max_ml_kg_min;
    if (o_.progress)
      o_.progress("two_mile_run:   " + fixedText(g.gait.cadence_steps_min, 0) +
                  " steps/min, flight " + fixedText(g.gait.flight_pct, 0) + " %, VO2 " +
                  fixedText(g.vo2_ml_kg_min, 1) + " mL/(kg min)" +
                  (found.cache_hit ? " (from the library)" : "") + ", " +
                  (g.within_sustainable ? "within" : "beyond") + " the sustainable uptake; " +
                  mostLoadedGroup(g.gait) + " at " +
                  fixedText(g.gait.peak_load[mostLoadedIndex(g.gait)], 2) + " of its strength");
    solved_[k] = out_.gaits.size();
    out_.gaits.push_back(std::move(g));
    return &out_.gaits.back();
  }

  static int mostLoadedIndex(const MarchGait& g) {
    int most = 0;
    for (int k = 1; k < kNumJointGroups; ++k)
      if (g.peak_load[k] > g.peak_load[most]) most = k;
    return most;
  }
  static std::string mostLoadedGroup(const MarchGait& g) {
    return physiology::toString(physiology::kAllJointGroups[mostLoadedIndex(g)]);
  }
  /// Of the groups at (within 1 % of) their strength somewhere in the gait, the one with the
  /// highest mean load.
  /// The joint group whose strength bound the faster candidate Ipopt found infeasible; when
  /// another constraint bound, the group of the fastest gait at its strength with the highest
  /// mean load.
  std::string cappingGroup(const MarchGait& fastest) const {
    const std::optional<physiology::JointGroup> group = bindingJointGroup(last_binding_);
    return group ? physiology::toString(*group) : bindingGroup(fastest);
  }

  static std::string bindingGroup(const MarchGait& g) {
    const double peak = g.peak_load[mostLoadedIndex(g)];
    int binding = mostLoadedIndex(g);
    for (int k = 0; k < kNumJointGroups; ++k)
      if (g.peak_load[k] >= peak - 0.01 && g.mean_load[k] > g.mean_load[binding]) binding = k;
    return physiology::toString(physiology::kAllJointGroups[binding]);
  }

  /// Follows the physiology along the run at the pace, slowing it while a limit binds: by 1 %
  /// while the run enters the core-temperature limit before the finish; with
  /// fatigue_limits_pace, to the next slower candidate while the gait at the pace is not feasible
  /// within the strength fatigue leaves at the finish.
  void followPhysiology(int k) {
    for (;;) {
      const RunningGait* gait = &out_.gaits[solved_.at(k)];
      runHeatLimited(gait->gait);
      const int worst = leastCapacity();
      if (!o_.check_fatigue || out_.residual_capacity[worst] >= 1.0 - kCapacityDrop) break;
      // The pace's candidate solved again at the strength left at the finish.
      const int at = std::min(k, candidate(out_.speed_m_s));
      GroupValues capacity{};
      for (int g = 0; g < kNumJointGroups; ++g)
        capacity[g] = quantizedStrengthScale(out_.residual_capacity[g], kCapacityDrop);
      const GaitScenario sc = runningGaitScenario(person_, o_, speedOf(at), capacity);
      if (o_.progress)
        o_.progress("two_mile_run: the " + fixedText(speedOf(at), 2) +
                    " m/s gait at the strength " + "left at the finish (" +
                    physiology::toString(physiology::kAllJointGroups[worst]) + " " +
                    fixedText(capacity[worst], 2) + ")");
      const LibraryGait fatigued = library_.gait(sc, &out_.gaits[solved_.at(at)].gait.solution);
      out_.fatigued_gait_status = fatigued.solution.status;
      out_.fatigued_capacity = capacity;
      out_.fatigued_gait_speed_m_s = speedOf(at);
      out_.fatigued_gait_feasible = fatigued.solution.success;
      if (fatigued.solution.success) break;
      const bool infeasible = engine::isInfeasibleStatus(fatigued.solution.status);
      if (o_.progress)
        o_.progress("two_mile_run:   no gait within the strength left: Ipopt " +
                    fatigued.solution.status);
      if (!o_.fatigue_limits_pace) break;
      if (!infeasible)
        throw std::runtime_error("two_mile_run: the fatigued gait at " + fixedText(speedOf(at), 2) +
                                 " m/s was not solved: Ipopt " + fatigued.solution.status);
      // The group whose strength Ipopt could least meet; the most fatigued one when another
      // constraint bound.
      const engine::BindingConstraint& b = fatigued.solution.binding;
      const std::optional<physiology::JointGroup> binding = bindingJointGroup(b);
      out_.limiting_factor = std::string("fatigue_") +
                             physiology::toString(binding ? *binding
                                                          : physiology::kAllJointGroups[worst]);
      out_.fatigued_binding = b.description;
      k = at - 1;
      if (k < candidate(o_.min_speed_m_s, true))
        throw std::runtime_error("two_mile_run: fatigue leaves no gait at " +
                                 fixedText(speedOf(k + 1), 2) + " m/s or faster");
      if (!gaitAt(k, &out_.gaits[solved_.at(at)])) throw noGait(k, "a slower candidate");
      const double rate_W = out_.gaits[solved_.at(k)].gait.metabolic_rate_W;
      rate_of_speed_ = [rate_W, v0 = speedOf(k)](double v) { return rate_W * v / v0; };
      out_.speed_m_s = speedOf(k);
      out_.race_gait = static_cast<int>(solved_.at(k));
    }
    out_.time_s = o_.distance_m / out_.speed_m_s;
    out_.sustainable_fraction = physiology::sustainableVo2maxFraction(out_.time_s);
    out_.vo2_ml_kg_min = vo2_ml_kg_min(out_.metabolic_rate_W);
  }

  /// The physiology at the pace, slowed by 1 % while the core temperature limit is entered before
  /// the finish.
  void runHeatLimited(const MarchGait& gait) {
    constexpr int kMaxSlowdowns = 60;
    const double pace = out_.speed_m_s;
    auto within = [&](int slow) {
      const double v = pace * (1.0 - 0.01 * slow);
      const std::string limit = runPhysiology(gait, v, rate_of_speed_(v));
      if (!limit.empty() && limit != "core_temperature")
        throw std::runtime_error("two_mile_run: the physiology left its range: " + limit);
      return limit.empty();
    };
    int slow = 0;
    if (!within(0)) {
      // The fewest 1 % steps that finish within the limit (a slower run ends cooler), by
      // bisection.
      if (!within(kMaxSlowdowns))
        throw std::runtime_error("two_mile_run: core temperature above " +
                                 fixedText(o_.core_temp_limit_C, 1) +
                                 " C before the finish even at " +
                                 fixedText(pace * (1.0 - 0.01 * kMaxSlowdowns), 2) + " m/s");
      int hot = 0, ok = kMaxSlowdowns;
      while (ok - hot > 1) {
        const int mid = (hot + ok) / 2;
        (within(mid) ? ok : hot) = mid;
      }
      slow = ok;
      if (!within(slow)) throw std::logic_error("two_mile_run: the heat bisection lost its bound");
      out_.limiting_factor = "core_temperature";
    }
    out_.speed_m_s = pace * (1.0 - 0.01 * slow);
    out_.metabolic_rate_W = rate_of_speed_(out_.speed_m_s);
  }

  int leastCapacity() const {
    int worst = 0;
    for (int g = 1; g < kNumJointGroups; ++g)
      if (out_.residual_capacity[g] < out_.residual_capacity[worst]) worst = g;
    return worst;
  }

  double vo2_ml_kg_min(double rate_W) const {
    return 1000.0 * physiology::oxygenUptakeForMetabolicRate_L_min(rate_W, vo2max_L_min_) /
           person_.body.mass_kg;
  }

  /// The physiology of the whole run at v; "" when it finishes within the limits, else the limit.
  std::string runPhysiology(const MarchGait& gait, double v, double rate_W) {
    physiology::PhysiologyOptions options;
    options.core_temp_limit_C = o_.core_temp_limit_C;
    physiology::PhysiologyRun run(phys_person_, options);
    physiology::DemandSample d;
    d.kind = physiology::DemandKind::MetabolicRate;
    d.metabolic_rate_W = rate_W;
    d.speed_m_s = v;
    d.target_load = gait.mean_load;
    d.rest_fraction = gait.rest_fraction;
    run.hold(d, o_.environment);
    const double finish_s = o_.distance_m / v;
    out_.physiology = {run.sample()};
    bool too_hot = false;
    for (double t = 10.0; !too_hot; t = std::min(t + 10.0, finish_s)) {
      const auto events = run.advanceTo(
          t, [](const physiology::PhysiologyEvent& e) { return e.name == "core_temperature"; });
      out_.physiology.push_back(run.sample());
      too_hot = !events.empty() && events.back().name == "core_temperature";
      if (run.outOfRange()) return run.outOfRange()->name;
      if (t >= finish_s) break;
    }
    if (too_hot) return "core_temperature";
    for (int k = 0; k < kNumJointGroups; ++k)
      out_.residual_capacity[k] = run.residualCapacity(physiology::kAllJointGroups[k]);
    return "";
  }

  void replay() {
    const RunningGait& g = out_.gaits.at(static_cast<size_t>(out_.race_gait));
    if (o_.progress)
      o_.progress("two_mile_run: replaying the " + fixedText(g.gait.scenario.speed_m_s, 2) +
                  " m/s gait in the forward simulator");
    const GaitSetup setup = buildGait(g.gait.scenario);
    GaitVerificationOptions replay;
    replay.strides = o_.replay_strides;
    replay.feedback_frequency_hz = o_.feedback_frequency_hz;
    out_.verification = verifyGait(setup, g.gait.stride, replay);
  }

  const FitnessPerson& person_;
  GaitLibrary& library_;
  const TwoMileRunOptions& o_;
  physiology::Person phys_person_;
  double vo2max_L_min_ = 0.0;
  TwoMileRunPrediction out_;
  std::map<int, size_t> solved_;  ///< candidate -> index into out_.gaits
  /// The metabolic rate of running at a speed near the pace, W.
  std::function<double(double)> rate_of_speed_;
  std::string last_status_;
  bool last_infeasible_ = false;
  engine::BindingConstraint last_binding_;  ///< of the last candidate Ipopt found infeasible
};

}  // namespace

physiology::Person physiologyPerson(const FitnessPerson& person) {
  physiology::Person p;
  p.sex = person.body.sex;
  p.age_years = person.age_years;
  p.mass_kg = person.body.mass_kg;
  p.stature_m = person.body.stature_m;
  p.vo2max_ml_kg_min = person.vo2max_ml_kg_min;
  return p;
}

GaitScenario runningGaitScenario(const FitnessPerson& person, const TwoMileRunOptions& o,
                                 double speed_m_s, const GroupValues& capacity) {
  GaitScenario sc;
  sc.name = "two-mile-run gait";
  sc.source = "dhsim fitness-test";
  sc.avatar.body = person.body;
  sc.age_years = person.age_years;
  sc.speed_m_s = speed_m_s;
  sc.model = "sagittal";
  sc.guess = "compass";
  sc.intervals = o.intervals;
  sc.half_stride = true;
  sc.min_stride_s = o.min_stride_s;
  sc.max_stride_s = o.max_stride_s;
  sc.solver.max_iterations = o.max_iterations;
  sc.solver.threads = o.threads;
  for (int k = 0; k < kNumJointGroups; ++k) {
    const JointGroup group = physiology::kAllJointGroups[k];
    const auto extra = person.group_strength_scale.find(group);
    const double scale = person.strength_scale * capacity[k] *
                         (extra == person.group_strength_scale.end() ? 1.0 : extra->second);
    if (scale != 1.0) sc.strength_scale[physiology::toString(group)] = scale;
  }
  return sc;
}

TwoMileRunPrediction predictTwoMileRun(const FitnessPerson& person, GaitLibrary& library,
                                       const TwoMileRunOptions& options) {
  return TwoMileRun(person, library, options).predict();
}

}  // namespace dhsim::studies
