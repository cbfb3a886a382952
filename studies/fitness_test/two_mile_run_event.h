#pragma once
// The 2-mile run: the even pace a person holds over 3,218.7 m, from their aerobic capacity and the
// running economy of their own predicted gait.
//
// Running gaits are predicted by the gait machinery (studies/gait/gait_problem.h) on the sagittal
// model of the person, at candidate speeds that are multiples of a step: nothing of the run is
// prescribed, neither cadence nor the flight phase. Each gait's mean gross metabolic rate (the
// Santos estimate) is its oxygen cost, with the energy equivalent of the intensity's RER. The race
// pace is where the cost, linear between the two candidate gaits around it, equals the share of
// VO2max a race of that duration can be run at (Daniels & Gilbert 1979, physiology/race_pace.h).
// The search starts at the candidate below the pace Daniels' economy would give, or at 3 m/s if
// that is slower (from its walking-like built-in guess the gait problem finds running up to about
// 3 m/s), and moves one step at a time, each gait warm-started from its slower or faster
// neighbour, until the pace is bracketed; a speed at which Ipopt finds no gait within the
// person's strength from its slower neighbour's gait caps the pace at the fastest gait found
// (limited by strength, not by VO2max).
//
// The run is then followed by the physiology (CVODE): VO2 kinetics, heart rate, heat balance and
// the joint groups' three-compartment fatigue under the gait's loads, in the environment given.
// A run that enters the core-temperature limit before the finish is slowed in steps of 1 % until
// it does not. When a joint group has lost more than 5 % of its capacity by the finish, the gait
// at the pace is solved again with the strength left, and whether it is feasible is reported;
// with TwoMileRunOptions::fatigue_limits_pace an infeasible one drops the pace to the next slower
// candidate and the run is followed again. The limit is then what bound the pace. The gait at the
// candidate speed nearest the pace is replayed in Simbody's forward simulator.

#include <functional>
#include <string>
#include <vector>

#include "physiology/environment.h"
#include "physiology/physiology_simulation.h"
#include "studies/fitness_test/fitness_person.h"
#include "studies/gait/gait_library.h"
#include "studies/gait/gait_verification.h"
#include "studies/march/march_study.h"

namespace dhsim::studies {

/// Two miles, m.
constexpr double kTwoMiles_m = 2.0 * 1609.344;

struct TwoMileRunOptions {
  double distance_m = kTwoMiles_m;
  /// Candidate gait speeds are multiples of this, m/s, within [min_speed_m_s, max_speed_m_s].
  double speed_step_m_s = 0.25;
  double min_speed_m_s = 1.0, max_speed_m_s = 6.0;
  /// The gait problem: Hermite-Simpson intervals over half a stride, and the stride's bounds, s
  /// (free enough for the cadences of running, 150-250 steps/min).
  int intervals = 20;
  double min_stride_s = 0.3, max_stride_s = 1.0;
  int max_iterations = 3000;
  int threads = 0;
  physiology::Environment environment;
  double core_temp_limit_C = 39.5;
  /// Whether a gait infeasible within the strength left at the finish slows the pace. Off by
  /// default: the three-compartment parameters come from isometric and intermittent tasks (the
  /// hip's is a general value), and driven by running's loads against the isovelocity strength
  /// surfaces they take 25-60 % of the hip's capacity in a 15-30 minute run, slowing the
  /// 50th-percentile man to 1.75 m/s; the check is made and reported either way.
  bool fatigue_limits_pace = false;
  /// Whether the gait at the pace is solved again at the strength left at the finish at all.
  bool check_fatigue = true;
  /// The replay's PD bandwidth, Hz: running's impacts need more than walking's 5 Hz (at 5 Hz the
  /// 3 m/s run fell in its third stride; at 15 Hz it ran three strides within 0.2 deg RMS).
  double feedback_frequency_hz = 15.0;
  int replay_strides = 3;  ///< 0: not replayed (verification left empty)
  std::function<void(const std::string& line)> progress;
};

/// A gait the search solved (or took from the library).
struct RunningGait {
  /// Its scenario, solution, stride, metabolic rate, cadence, stance, flight and loads.
  MarchGait gait;
  double vo2_ml_kg_min = 0.0;
  bool within_sustainable = false;  ///< its cost within the sustainable uptake at its own pace
};

struct TwoMileRunPrediction {
  std::vector<RunningGait> gaits;  ///< in the order solved
  /// Speeds at which no gait was found, with Ipopt's status.
  std::vector<std::string> unsolved;
  double speed_m_s = 0.0;
  double time_s = 0.0;
  double vo2max_ml_kg_min = 0.0;
  double sustainable_fraction = 0.0;  ///< of VO2max, over the run's duration
  double vo2_ml_kg_min = 0.0;         ///< the gait's oxygen cost at the pace
  double metabolic_rate_W = 0.0;
  /// "vo2max" (the pace the aerobic capacity sustains), "strength_<group>" (no faster gait within
  /// strength: the group most loaded in the fastest one), "core_temperature" or "fatigue_<group>"
  /// (the physiology slowed the pace).
  std::string limiting_factor;
  /// The gait replayed and exported: the candidate nearest the pace (index into gaits).
  int race_gait = -1;
  GaitVerification verification;
  /// The person over the run, every 10 s and at the finish.
  std::vector<physiology::TimelineSample> physiology;
  /// Residual capacity of every joint group at the finish.
  GroupValues residual_capacity{};
  /// When a group lost more than 5 % of its capacity: the strengths (multiples of 0.05) the gait
  /// at the pace was solved again with, and Ipopt's status for it ("" when not needed; feasible
  /// only when solved, unknown when it failed otherwise than by infeasibility).
  GroupValues fatigued_capacity{};
  std::string fatigued_gait_status;
  /// When Ipopt found that gait infeasible: the constraint it could least meet, in words.
  std::string fatigued_binding;
  double fatigued_gait_speed_m_s = 0.0;
  bool fatigued_gait_feasible = false;
};

/// Predicts the run. Throws std::runtime_error when a gait solve fails other than by finding the
/// speed infeasible, or when even the slowest candidate costs more than the person sustains.
TwoMileRunPrediction predictTwoMileRun(const FitnessPerson& person, GaitLibrary& library,
                                       const TwoMileRunOptions& options = {});

/// The gait scenario of the run at `speed_m_s`: the person's sagittal model, level hard ground,
/// no load, the options' mesh, stride bounds and solver; each joint group's strength x its
/// residual `capacity` (fatigue; 1: fresh).
GaitScenario runningGaitScenario(const FitnessPerson& person, const TwoMileRunOptions& options,
                                 double speed_m_s, const GroupValues& capacity);

/// The physiology model's person for a fitness-test person (its VO2max, or the estimate for an
/// average fitness when none is given).
physiology::Person physiologyPerson(const FitnessPerson& person);

}  // namespace dhsim::studies
