#pragma once
// Files of a zone differentiation: points.csv, a VTK image volume (.vti, XML ASCII, for ParaView)
// and one gray-level PNG per z slice and measure (PLplot's cairo driver), with axis labels and a
// colour bar; unreachable voxels are drawn red.

#include <string>

#include "studies/ergonomics/zone_differentiation.h"

namespace dhsim::studies {

/// x, y, z (m), reachable (0/1), residual_m, then each measure's value and gray level.
void writeZoneCsv(const ZoneResult& zone, const std::string& path);

/// ImageData with point arrays `reachable` (UInt8), `<measure>_gray` (Int16, -1 unreachable) and
/// `<measure>` (Float64, NaN unreachable); origin the box's lower corner, spacing the grid's.
void writeZoneVti(const ZoneResult& zone, const std::string& path);

/// One PNG of the z slice `iz` for measure `m`. Throws std::runtime_error if it cannot be written.
void plotZoneSlice(const ZoneResult& zone, int m, int iz, const std::string& path_png,
                   const std::string& title);

}  // namespace dhsim::studies
