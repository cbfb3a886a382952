#include "physiology/physiology_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dhsim::physiology {

std::string eventName(int index) {
  switch (index) {
    case kEventCoreTemp:
      return "core_temperature";
    case kEventMassLoss:
      return "body_mass_loss";
    case kEventHeartRateMax:
      return "heart_rate_max";
    case kEventVo2maxOverload:
      return "vo2max_overload";
    case kEventCoreTempAboveRange:
      return "core_temperature_above_model_range";
    case kEventCoreTempBelowRange:
      return "core_temperature_below_model_range";
    case kEventMassLossBeyondRange:
      return "body_mass_loss_beyond_model_range";
    default:
      break;
  }
  return std::string("task_failure_") +
         toString(kAllJointGroups[static_cast<size_t>(index - kEventTaskFailureStart)]);
}

bool leavesModelRange(int event_index) {
  return event_index == kEventCoreTempAboveRange || event_index == kEventCoreTempBelowRange ||
         event_index == kEventMassLossBeyondRange;
}

TimelineSample timelineSample(const PhysiologyModel& model, double t_s,
                              const std::vector<double>& y, double drunk_L) {
  const PhysiologyRates r = model.evaluate(t_s, y.data(), nullptr);
  TimelineSample s;
  s.t_s = t_s;
  s.vo2_L_min = r.vo2_L_min;
  s.vo2_demand_L_min = r.vo2_demand_L_min;
  s.o2_deficit_L = y[kO2Deficit_L];
  s.hr_bpm = y[kHeartRate_bpm];
  s.core_temp_C = y[kCoreTemp_C];
  s.skin_temp_C = y[kSkinTemp_C];
  s.sweat_rate_L_h = r.sweat_L_s * 3600.0;
  s.respiratory_water_rate_L_h = r.respiratory_water_L_s * 3600.0;
  s.sweat_L = y[kSweat_L];
  s.respiratory_water_L = y[kRespiratoryWater_L];
  s.drunk_L = drunk_L;
  s.water_deficit_L = model.waterDeficit_L(y.data());
  s.body_mass_loss_pct = r.body_mass_loss_pct;
  s.energy_kJ = y[kEnergy_kJ];
  s.demand_energy_kJ = y[kDemandEnergy_kJ];
  s.metabolic_rate_W = r.metabolic_rate_W;
  s.demand_metabolic_rate_W = r.demand_rate_W;
  s.psi = r.psi;
  s.target_load = model.inputsAt(t_s).target_load;
  for (int j = 0; j < kNumJointGroups; ++j) {
    s.active[j] = y[kFatigueStart + 2 * j];
    s.fatigued[j] = y[kFatigueStart + 2 * j + 1];
    s.resting[j] = 1.0 - s.active[j] - s.fatigued[j];
  }
  return s;
}

namespace {

/// Sorted, duplicate-free times in (0, duration_s], and duration_s.
std::vector<double> timesInRange(std::vector<double> times, double duration_s) {
  times.push_back(duration_s);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.erase(std::remove_if(times.begin(), times.end(),
                             [&](double t) { return t <= 0.0 || t > duration_s; }),
              times.end());
  return times;
}

/// The input segments of the scenario between consecutive times of `cuts` (from 0), and for each
/// the demand sample and environment in force at its start.
struct InputTable {
  std::vector<InputSegment> segments;
  std::vector<const DemandSample*> demand;
  std::vector<const Environment*> environment;
};

InputTable buildInputTable(const PhysiologyModel& model, const Scenario& scenario,
                           const std::vector<double>& cuts) {
  static const DemandSample kRest{};
  InputTable table;
  table.segments.reserve(cuts.size());
  table.demand.reserve(cuts.size());
  table.environment.reserve(cuts.size());
  size_t demand_i = 0;
  size_t env_i = 0;
  double t0 = 0.0;
  for (double t1 : cuts) {
    while (demand_i + 1 < scenario.demand.size() && scenario.demand[demand_i + 1].time_s <= t0) {
      ++demand_i;
    }
    while (env_i < scenario.environment_changes.size() &&
           scenario.environment_changes[env_i].time_s <= t0) {
      ++env_i;
    }
    const Environment& env =
        env_i == 0 ? scenario.environment : scenario.environment_changes[env_i - 1].environment;
    const DemandSample& d = scenario.demand.empty() ? kRest : scenario.demand[demand_i];
    InputSegment segment;
    segment.t0_s = t0;
    segment.t1_s = t1;
    segment.begin = model.inputsFor(d, env);
    segment.end = segment.begin;
    if (d.ramp && demand_i + 1 < scenario.demand.size()) {
      // Linear from this sample to the next, in this segment's environment.
      const DemandSample& next = scenario.demand[demand_i + 1];
      const ModelInputs to = model.inputsFor(next, env);
      const ModelInputs from = segment.begin;
      const double span_s = next.time_s - d.time_s;
      segment.begin = lerp(from, to, (t0 - d.time_s) / span_s);
      segment.end = lerp(from, to, (t1 - d.time_s) / span_s);
    }
    table.segments.push_back(segment);
    table.demand.push_back(&d);
    table.environment.push_back(&env);
    t0 = t1;
  }
  return table;
}

/// Validates the scenario and the options; a motion must have been resolved into demand samples.
void checkSimulationInputs(const Scenario& scenario, const SimulationOptions& options) {
  validateScenario(scenario);
  if (scenario.motion) {
    throw std::invalid_argument("simulatePhysiology: motion.file = '" + scenario.motion->file +
                                "': resolve the motion with withMotionDemand() first");
  }
  if (options.progress && !(options.progress_interval_s > 0.0)) {
    throw std::invalid_argument("simulatePhysiology: progress_interval_s = " +
                                std::to_string(options.progress_interval_s) + ": must be positive");
  }
  if (!(options.output_interval_s >= 0.0) || !std::isfinite(options.output_interval_s)) {
    throw std::invalid_argument(
        "simulatePhysiology: output_interval_s = " + std::to_string(options.output_interval_s) +
        ": must be finite and >= 0");
  }
}

/// The times of a simulation, s.
struct TimeGrid {
  /// Ends of the input segments: demand samples, environment changes, drinks, ad libitum times
  /// and the duration (for duration 0: one empty segment, the start only).
  std::vector<double> cuts;
  /// Times a drink may be taken.
  std::vector<double> drink_times;
  /// Reported times: the segment boundaries and the output grid.
  std::vector<double> outputs;
};

TimeGrid timeGrid(const Scenario& scenario, const SimulationOptions& options) {
  TimeGrid grid;
  std::vector<double>& drink_times = grid.drink_times;
  std::vector<double>& cuts = grid.cuts;
  std::vector<double>& outputs = grid.outputs;
  for (const auto& d : scenario.drinks) drink_times.push_back(d.time_s);
  if (scenario.ad_libitum) {
    for (int k = 1; k * scenario.ad_libitum->interval_s < scenario.duration_s; ++k) {
      drink_times.push_back(k * scenario.ad_libitum->interval_s);
    }
  }
  std::vector<double> cut_times = drink_times;
  for (const auto& d : scenario.demand) cut_times.push_back(d.time_s);
  for (const auto& e : scenario.environment_changes) cut_times.push_back(e.time_s);
  cuts = timesInRange(cut_times, scenario.duration_s);
  drink_times = timesInRange(drink_times, scenario.duration_s);
  outputs = cuts;
  if (cuts.empty()) cuts.push_back(0.0);
  if (options.output_interval_s > 0.0) {
    for (int k = 1; k * options.output_interval_s < scenario.duration_s; ++k) {
      outputs.push_back(k * options.output_interval_s);
    }
    outputs = timesInRange(outputs, scenario.duration_s);
  }
  return grid;
}

/// Where CVODE stops along the input table, and where it restarts.
struct Stretches {
  const InputTable& table;
  const std::vector<double>& drink_times;

  /// A stretch ends where the inputs jump or a drink may be taken; CVODE stops there.
  bool breaksAfter(size_t i) const {
    const std::vector<InputSegment>& segments = table.segments;
    if (i + 1 >= segments.size()) return true;
    if (!(segments[i].end == segments[i + 1].begin)) return true;
    return std::binary_search(drink_times.begin(), drink_times.end(), segments[i].t1_s);
  }

  /// A jump in the environment, the kind of demand or a target load restarts CVODE (a load step
  /// drives the stiff 3CC controller, which restarting resolves in fewer steps); a new rate or
  /// speed of the same kind (say 1 s samples of a march) is left to CVODE's step control.
  bool restartsAfter(size_t i) const {
    const std::vector<InputSegment>& segments = table.segments;
    const size_t j = i + 1;
    return table.environment[i] != table.environment[j] ||
           table.demand[i]->kind != table.demand[j]->kind ||
           segments[i].end.target_load != segments[j].begin.target_load;
  }
};

/// The water drunk along the timeline: the scheduled drinks and those of the ad libitum rule.
class Drinking {
 public:
  explicit Drinking(const Scenario& scenario) : scenario_(scenario) {}

  /// Takes the drinks due by t_s, the ad libitum one from the water deficit in state y; each into
  /// result.drinks. True if any was taken.
  bool apply(double t_s, PhysiologyModel& model, const std::vector<double>& y,
             PhysiologyResult& result) {
    bool any = false;
    while (drink_i_ < scenario_.drinks.size() && scenario_.drinks[drink_i_].time_s <= t_s) {
      drunk_L_ += scenario_.drinks[drink_i_].volume_L;
      result.drinks.push_back(scenario_.drinks[drink_i_]);
      ++drink_i_;
      any = true;
    }
    if (scenario_.ad_libitum && t_s >= ad_libitum_k_ * scenario_.ad_libitum->interval_s) {
      ++ad_libitum_k_;
      model.setDrunk(drunk_L_);
      const double volume_L =
          std::clamp(model.waterDeficit_L(y.data()) - scenario_.ad_libitum->tolerated_deficit_L,
                     0.0, scenario_.ad_libitum->max_volume_L);
      if (volume_L > 0.0) {
        drunk_L_ += volume_L;
        result.drinks.push_back({t_s, volume_L});
        any = true;
      }
    }
    return any;
  }

  /// Water drunk so far, L.
  double drunkL() const { return drunk_L_; }

 private:
  const Scenario& scenario_;
  size_t drink_i_ = 0;
  double drunk_L_ = 0.0;
  int ad_libitum_k_ = 1;
};

/// Integrates stretch by stretch, recording the samples at the output times, the events as their
/// functions cross zero, and calling `progress`.
class TimelineIntegration {
 public:
  TimelineIntegration(PhysiologyModel& model, CvodeIntegrator& integrator,
                      const SimulationOptions& options, const std::vector<double>& outputs,
                      const Drinking& drinking, std::vector<double>& y, PhysiologyResult& result)
      : model_(model),
        integrator_(integrator),
        options_(options),
        outputs_(outputs),
        drinking_(drinking),
        y_(y),
        result_(result),
        next_report_s_(options.progress_interval_s) {
    model_.eventFunctions(0.0, y_.data(), g_.data());
    for (int i = 0; i < kNumEvents; ++i) beyond_[i] = g_[i] > 0.0;
  }

  /// Integrates to the end of the stretch, stop_s, or to where the person leaves the model's
  /// range (result.out_of_range).
  void integrateStretch(double stop_s) {
    while (true) {
      double target_s = stop_s;
      if (output_i_ < outputs_.size() && outputs_[output_i_] < target_s)
        target_s = outputs_[output_i_];
      if (options_.progress && next_report_s_ < target_s) target_s = next_report_s_;
      const IntegrationResult step = integrator_.advanceTo(target_s, stop_s);
      t_s_ = step.t_s;
      y_ = integrator_.state();
      recordEvents(step);
      if (result_.out_of_range) {
        result_.samples.push_back(timelineSample(model_, t_s_, y_, drinking_.drunkL()));
        break;
      }
      if (options_.progress && t_s_ >= next_report_s_) {
        options_.progress(t_s_);
        last_report_s_ = t_s_;
        next_report_s_ =
            (std::floor(t_s_ / options_.progress_interval_s) + 1.0) * options_.progress_interval_s;
      }
      if (step.event && t_s_ < target_s) continue;
      while (output_i_ < outputs_.size() && outputs_[output_i_] <= t_s_) {
        if (outputs_[output_i_] == t_s_)
          result_.samples.push_back(timelineSample(model_, t_s_, y_, drinking_.drunkL()));
        ++output_i_;
      }
      if (t_s_ >= stop_s) break;
    }
  }

  /// The last progress call, at the end of the timeline.
  void finishProgress() const {
    if (options_.progress && t_s_ != last_report_s_) options_.progress(t_s_);
  }

  double time() const { return t_s_; }

 private:
  /// Each event function that crossed into its limit at the step's end is an event.
  void recordEvents(const IntegrationResult& step) {
    model_.eventFunctions(t_s_, y_.data(), g_.data());
    for (int i = 0; i < kNumEvents; ++i) {
      const bool now = step.event && i == step.event_index ? !beyond_[i] : g_[i] > 0.0;
      if (now && !beyond_[i]) {
        result_.events.push_back({eventName(i), t_s_});
        if (leavesModelRange(i) && !result_.out_of_range)
          result_.out_of_range = result_.events.back();
      }
      beyond_[i] = now;
    }
  }

  PhysiologyModel& model_;
  CvodeIntegrator& integrator_;
  const SimulationOptions& options_;
  const std::vector<double>& outputs_;
  const Drinking& drinking_;
  std::vector<double>& y_;
  PhysiologyResult& result_;
  std::array<bool, kNumEvents> beyond_{};
  std::array<double, kNumEvents> g_{};
  double t_s_ = 0.0;
  double next_report_s_;
  double last_report_s_ = -1.0;
  size_t output_i_ = 0;
};

}  // namespace

PhysiologyResult simulatePhysiology(const Scenario& scenario, const SimulationOptions& options) {
  checkSimulationInputs(scenario, options);
  PhysiologyModel model(scenario.person, options.model);
  PhysiologyResult result;
  const TimeGrid grid = timeGrid(scenario, options);
  result.samples.reserve(grid.outputs.size() + 1);

  const InputTable table = buildInputTable(model, scenario, grid.cuts);
  const std::vector<InputSegment>& segments = table.segments;
  const size_t num_segments = segments.size();
  const Stretches stretches{table, grid.drink_times};

  const auto init = model.initialState();
  std::vector<double> y(init.begin(), init.end());
  Drinking drinking(scenario);
  drinking.apply(0.0, model, y, result);
  model.setDrunk(drinking.drunkL());
  size_t first = 0;
  size_t last = 0;  // the stretch: segments [first, last]
  while (!stretches.breaksAfter(last)) ++last;
  model.setInputSegments(segments.data(), last - first + 1);
  CvodeIntegrator integrator(model, options.cvode);
  integrator.initialize(0.0, y);
  result.samples.push_back(timelineSample(model, 0.0, y, drinking.drunkL()));

  TimelineIntegration run(model, integrator, options, grid.outputs, drinking, y, result);
  while (true) {
    run.integrateStretch(segments[last].t1_s);
    if (result.out_of_range || last + 1 >= num_segments) break;
    bool restart = stretches.restartsAfter(last);
    if (drinking.apply(run.time(), model, y, result)) {
      model.setDrunk(drinking.drunkL());
      restart = true;
    }
    first = last + 1;
    last = first;
    while (!stretches.breaksAfter(last)) ++last;
    model.setInputSegments(segments.data() + first, last - first + 1);
    if (restart) {
      result.steps += integrator.numSteps();
      result.rhs_evaluations += integrator.numRhsEvaluations();
      integrator.initialize(run.time(), y);
    }
  }
  run.finishProgress();
  result.steps += integrator.numSteps();
  result.rhs_evaluations += integrator.numRhsEvaluations();
  return result;
}

}  // namespace dhsim::physiology
