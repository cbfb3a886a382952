#pragma once
// The documented range of every number of a physiology scenario file (scenario_reader.h), shared
// by the reader, which checks each number as it reads it, and by validateScenario(),
// validatePerson() and validateEnvironment(), which check scenarios built in code.

#include "models/field_range.h"

namespace dhsim::physiology {

/// Longest timeline dhsim integrates, s (30 days).
constexpr double kMaxDuration_s = 30.0 * 86400.0;

/// Most demand samples a timeline may hold once a repeated motion is laid out over it.
constexpr long kMaxDemandSamples = 5'000'000;

const models::FieldRanges& physiologyScenarioRanges();

}  // namespace dhsim::physiology
