#pragma once
// The inputs dhsim's fuzz targets feed: each takes arbitrary bytes, hands them to one loader as a
// user's file (or command line) would reach it, and returns normally whether the loader accepts or
// refuses them with its documented error. Anything else, an unexpected exception type (a
// std::logic_error from a missing documented range, say), a crash, a hang, a leak or a sanitizer
// report, is a finding. The same functions replay the seed corpora and every crasher found in the
// regression test (tests/fuzz/fuzz_regression_test.cpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dhsim::fuzz {

/// One fuzzed input kind: its name (the corpus folder under tests/fuzz/corpus and
/// tests/fuzz/regressions) and its entry point.
struct FuzzInput {
  const char* name;
  void (*consume)(const uint8_t* data, size_t size);
};

void avatarFile(const uint8_t* data, size_t size);
void simulationScenario(const uint8_t* data, size_t size);
void leverScenario(const uint8_t* data, size_t size);
void gaitScenario(const uint8_t* data, size_t size);
void marchScenario(const uint8_t* data, size_t size);
void fitnessTestScenario(const uint8_t* data, size_t size);
void ergonomicsScenario(const uint8_t* data, size_t size);
void physiologyScenario(const uint8_t* data, size_t size);
void stoFile(const uint8_t* data, size_t size);
void sweepFile(const uint8_t* data, size_t size);
/// Arguments separated by newlines, parsed (not run) as `dhsim ARGS`.
void commandLine(const uint8_t* data, size_t size);

/// Every fuzzed input kind.
const std::vector<FuzzInput>& fuzzInputs();

}  // namespace dhsim::fuzz
