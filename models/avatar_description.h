#pragma once
// An avatar description file as written: DH branches, segments and points, with lengths and masses
// possibly given as fractions of stature and body mass. scaleAvatar() turns it into an AvatarModel.
//
// File format (YAML):
//   units: {length: stature | m, mass: body_mass | kg, angle: deg | rad}
//   body: {sex: male, stature: 1.715, mass: 76.5}        # only in files already scaled (m, kg)
//   include: other.yaml          # optional, relative to this file: branches, segments and points
//                                # of another file come first; a segment or point named again
//                                # here replaces its twin. At most 8 files deep; no cycles.
//   branches:
//     - name: leg_r
//       parent: pelvis_tilt          # a row name, or "ground"
//       rows:                         # standard DH, T = Rz(theta) Tz(d) Tx(a) Rx(alpha)
//         - {name: knee_flexion_r, type: revolute | prismatic | fixed, theta, d, a, alpha,
//            lower, upper, neutral, stiffness}   # joint variable adds to theta (revolute) or d
//   segments:                         # rigid masses moving with a row's frame
//     - {name, frame, deleva: thigh, share: 1, proximal: [x,y,z], distal: [x,y,z],
//        mediolateral: [x,y,z] | inertia: cylinder}        # de Leva 1996 by sex
//     - {name, frame, mass, com: [x,y,z], inertia: [Ixx,Iyy,Izz,Ixy,Ixz,Iyz], proximal, distal,
//        radius}                                            # explicit (scaled files)
//   points:
//     - {name, frame, position: [x,y,z]}                    # in the frame
// Vectors are in the frame's own coordinates. Stiffness is N m/rad (revolute) or N/m (prismatic).
// Every number has a documented range (avatarFileRanges(), listed in docs/input-ranges.md).

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/body_dimensions.h"
#include "models/field_range.h"

namespace dhsim::models {

/// A malformed or non-physical avatar file. what() names the file, the field and the value.
class AvatarFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class JointType { Revolute, Prismatic, Fixed };
const char* toString(JointType type);

enum class LengthUnit { Meter, Stature };
enum class MassUnit { Kilogram, BodyMass };

/// One DH row. Angles in rad; lengths in the file's length unit (prismatic limits and neutral too);
/// stiffness in N m/rad or N/m.
struct DhRowDescription {
  std::string name;
  JointType type = JointType::Revolute;
  double theta = 0.0, d = 0.0, a = 0.0, alpha = 0.0;
  double lower = 0.0, upper = 0.0, neutral = 0.0, stiffness = 0.0;
};

struct BranchDescription {
  std::string name;
  std::string parent;  ///< a row name or "ground"
  std::vector<DhRowDescription> rows;
};

/// A segment either derived from de Leva 1996 (`deleva` non-empty) or given explicitly.
struct SegmentDescription {
  std::string name;
  std::string frame;
  std::string deleva;     ///< de Leva segment name; empty for explicit inertia
  double share = 1.0;     ///< fraction of the de Leva segment's mass this part carries
  bool cylinder = false;  ///< CoM at mid-length and solid-cylinder inertia instead of de Leva's
  Eigen::Vector3d proximal = Eigen::Vector3d::Zero();  ///< proximal endpoint, in the frame
  Eigen::Vector3d distal = Eigen::Vector3d::Zero();    ///< distal endpoint, in the frame
  /// Medio-lateral direction in the frame: de Leva's transverse axis. The sagittal axis is the one
  /// perpendicular to it and to the long axis (antero-posterior for upright segments).
  Eigen::Vector3d mediolateral = Eigen::Vector3d::UnitY();
  // explicit form (mass unit of the file; lengths in its length unit)
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CoM, frame axes
  double radius = 0.0;                                ///< display radius
};

struct PointDescription {
  std::string name;
  std::string frame;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in the frame
};

struct AvatarDescription {
  std::string source;  ///< file path, for messages
  LengthUnit length_unit = LengthUnit::Meter;
  MassUnit mass_unit = MassUnit::Kilogram;
  std::optional<BodyDimensions> body;  ///< present in scaled files
  std::vector<BranchDescription> branches;
  std::vector<SegmentDescription> segments;
  std::vector<PointDescription> points;
};

/// Reads and checks an avatar file (structure, types, finite numbers, limits, units, unique names,
/// known parents and frames). Throws AvatarFileError.
AvatarDescription loadAvatarDescription(const std::string& path);

/// The documented range of every number of an avatar file.
const FieldRanges& avatarFileRanges();

/// The built-in descriptions: the 55-DOF gross body, or with a 25-DOF hand per side (105 DOFs).
std::string builtinAvatarPath(bool with_hands);

}  // namespace dhsim::models
