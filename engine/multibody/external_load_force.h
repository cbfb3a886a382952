#pragma once
// Simbody force element applying ExternalLoads at named points. Internal to engine/.

#include <Simbody.h>

#include <vector>

#include "engine/multibody/external_load.h"

namespace dhsim::engine {

struct ResolvedExternalLoad {
  ExternalLoad load;
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station_B;  ///< the point in its body frame, m
};

class ExternalLoadForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit ExternalLoadForce(const SimTK::SimbodyMatterSubsystem& matter) : matter_(matter) {}
  void setLoads(std::vector<ResolvedExternalLoad> loads) { loads_ = std::move(loads); }
  int numLoads() const { return static_cast<int>(loads_.size()); }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<ResolvedExternalLoad> loads_;
};

}  // namespace dhsim::engine
