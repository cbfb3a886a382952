#pragma once
// The linear algebra under Ipopt, set so that the same inputs give the same bytes.
//
// Two libraries under Ipopt made a solve depend on more than its inputs (measured; the test
// GaitCommand.SameInputsGiveTheSameBytes keeps it so):
// - SCOTCH 7, MUMPS's fill-reducing ordering, orders with several threads: the lever pull's first
//   step differed in its last bits from run to run and the solve with it (40 iterations: 240.3058,
//   240.3050, 240.6578 J). With one thread (SCOTCH_PTHREAD_NUMBER=1) every run gave the same bytes.
// - OpenBLAS picks its kernels by CPU when it is loaded. Its Haswell kernels (on AVX2 machines,
//   AMD Zen included) gave results whose last bits depend on where the heap put Ipopt's and MUMPS's
//   arrays: the sagittal gait of the tests took 442, 475 and 689 iterations to the same stop with
//   three malloc paddings (MALLOC_TOP_PAD_). The Sandy Bridge kernels (AVX without FMA) gave
//   identical bytes over every layout tried and run as fast on the MUMPS factorizations (the lever
//   pull's first 40 iterations: 8.4 s against 8.6 s; the reference BLAS 18.3 s).
// OpenBLAS reads its choice from the environment (OPENBLAS_CORETYPE) only when it is loaded, before
// main(), so the program sets it and starts itself again.

#include <string>

namespace dhsim::engine {

/// The OpenBLAS core type dhsim runs with on this CPU: "SandyBridge" with AVX, "Nehalem" with
/// SSE4.2, "Prescott" otherwise; "" off x86-64 (OpenBLAS's own choice stands).
const char* reproducibleBlasCore();

/// The core type useReproducibleLinearAlgebra() asks for: DHSIM_OPENBLAS_CORETYPE when set (to
/// measure another choice), else reproducibleBlasCore().
std::string chosenBlasCore();

/// Call first in main(). Sets SCOTCH_PTHREAD_NUMBER=1. When OPENBLAS_CORETYPE is not
/// chosenBlasCore() (unset, or set for the whole machine: some images set it to Haswell), sets it
/// so and replaces the process by a fresh start of the same program with the same arguments (the
/// process id stays, so MPI launchers and shells see one process). If the program cannot be
/// started again it goes on with the kernels already loaded: blasKernels() says which.
void useReproducibleLinearAlgebra(char** argv);

/// The BLAS in use as OpenBLAS names it ("OpenBLAS 0.3.21 NO_LAPACKE DYNAMIC_ARCH NO_AFFINITY
/// Sandybridge SINGLE_THREADED"), or "not OpenBLAS" (the reference BLAS, BLIS, ...).
std::string blasKernels();

}  // namespace dhsim::engine
