// Every seed of the fuzz corpora and every input a fuzzer once found crashing (tests/fuzz/corpus,
// tests/fuzz/regressions), replayed through the fuzz targets' own entry points in the normal test
// suite: each must be accepted or refused with its loader's documented error.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/fuzz/fuzz_inputs.h"

namespace {

namespace fs = std::filesystem;

int replay(const dhsim::fuzz::FuzzInput& input, const char* set) {
  const fs::path dir = fs::path(DHSIM_SOURCE_DIR) / "tests" / "fuzz" / set / input.name;
  int count = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream is(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(input.consume(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    ++count;
  }
  return count;
}

TEST(FuzzRegression, EverySeedAndEveryCrasherFoundIsHandled) {
  for (const dhsim::fuzz::FuzzInput& input : dhsim::fuzz::fuzzInputs()) {
    const int seeds = replay(input, "corpus");
    const int crashers = replay(input, "regressions");
    std::cout << "[measure] " << input.name << ": " << seeds << " seeds, " << crashers
              << " former crashers\n";
    EXPECT_GT(seeds, 0) << input.name << " has no seed corpus";
  }
}

}  // namespace
