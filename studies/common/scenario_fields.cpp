#include "studies/common/scenario_fields.h"

namespace dhsim::studies {

std::vector<models::FieldRange> withSolverSection(std::vector<models::FieldRange> rows) {
  rows.insert(rows.end(),
              {
                  {"solver.max_iterations", "1", 1, 100000, "Ipopt's iteration limit"},
                  {"solver.tolerance", "1", 1e-14, 1.0, "Ipopt's convergence tolerance"},
                  {"solver.constraint_tolerance", "1", 1e-14, 1.0, "Ipopt's constraint tolerance"},
                  {"solver.max_wall_s", "s", 0.0, 1e6, "wall-clock limit of the solve (0: none)"},
                  {"solver.threads", "1", 0, 256, "collocation threads (0: one per core)"},
                  {"solver.ipopt.*", "1", -1e19, 1e19,
                   "a numeric Ipopt option, passed by name (Ipopt checks its own range when the "
                   "solve starts)"},
              });
  return rows;
}

}  // namespace dhsim::studies
