// A libFuzzer target: DHSIM_FUZZ_INPUT names the input kind (tests/fuzz/fuzz_inputs.h) this
// executable feeds.

#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  dhsim::fuzz::DHSIM_FUZZ_INPUT(data, size);
  return 0;
}
