#include "engine/optimal_control/reproducible_linear_algebra.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace dhsim::engine {

const char* reproducibleBlasCore() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx")) return "SandyBridge";
  if (__builtin_cpu_supports("sse4.2")) return "Nehalem";
  return "Prescott";
#else
  return "";
#endif
}

std::string chosenBlasCore() {
  const char* asked = std::getenv("DHSIM_OPENBLAS_CORETYPE");
  return asked != nullptr ? std::string(asked) : std::string(reproducibleBlasCore());
}

void useReproducibleLinearAlgebra(char** argv) {
  ::setenv("SCOTCH_PTHREAD_NUMBER", "1", 1);
  const std::string core = chosenBlasCore();
  const char* current = std::getenv("OPENBLAS_CORETYPE");
  if (core.empty() || argv == nullptr || (current != nullptr && core == current)) return;
  if (::setenv("OPENBLAS_CORETYPE", core.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

std::string blasKernels() {
  using Config = char* (*)();
  auto config = reinterpret_cast<Config>(::dlsym(RTLD_DEFAULT, "openblas_get_config"));
  if (config == nullptr) return "not OpenBLAS";
  const char* text = config();
  return text != nullptr ? std::string(text) : "OpenBLAS";
}

}  // namespace dhsim::engine
