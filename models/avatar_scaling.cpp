#include "models/avatar_scaling.h"

#include <cmath>
#include <map>
#include <sstream>

#include "models/de_leva_1996.h"

namespace dhsim::models {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Whole-body density used for display radii and cylinder parts, kg/m^3.
constexpr double kBodyDensity_kg_m3 = 1050.0;

double cylinderRadius(double mass_kg, double length_m) {
  return std::sqrt(mass_kg / (kBodyDensity_kg_m3 * kPi * length_m));
}

/// Inertia about the CoM of a de Leva segment: m L^2 (r_s^2 e_s e_s' + r_t^2 e_t e_t' + r_l^2 e_l
/// e_l').
Eigen::Matrix3d deLevaInertia(const SegmentInertiaFractions& f, double mass, double length,
                              const Eigen::Vector3d& e_long, const Eigen::Vector3d& e_trans) {
  const Eigen::Vector3d e_sag = e_long.cross(e_trans);
  const double l2 = length * length;
  return mass * l2 *
         (f.radius_sagittal * f.radius_sagittal * e_sag * e_sag.transpose() +
          f.radius_transverse * f.radius_transverse * e_trans * e_trans.transpose() +
          f.radius_longitudinal * f.radius_longitudinal * e_long * e_long.transpose());
}

Eigen::Matrix3d cylinderInertia(double mass, double length, double radius,
                                const Eigen::Vector3d& e_long) {
  const double i_perp = mass * (3.0 * radius * radius + length * length) / 12.0;
  const double i_long = 0.5 * mass * radius * radius;
  return i_perp * Eigen::Matrix3d::Identity() + (i_long - i_perp) * e_long * e_long.transpose();
}

[[noreturn]] void fail(const std::string& src, const std::string& field, const std::string& what) {
  throw AvatarFileError(src + ": " + field + ": " + what);
}

/// The body a description is scaled to: its own when the file is scaled to one, else body_in.
BodyDimensions bodyToScaleTo(const AvatarDescription& description,
                             const std::optional<BodyDimensions>& body_in) {
  const std::string& src = description.source;
  BodyDimensions body;
  if (description.body) {
    if (body_in) {
      throw std::invalid_argument(src + " is already scaled to a body (" +
                                  std::string(toString(description.body->sex)) +
                                  "); it takes no sex, stature or mass");
    }
    body = *description.body;
  } else {
    if (!body_in) throw std::invalid_argument(src + " is generic: it needs a body to scale to");
    body = *body_in;
    validateBodyDimensions(body);
  }
  return body;
}

/// The DH tree of a description, lengths (and prismatic limits) times L, m per file unit.
struct ScaledTree {
  std::vector<DhFrame> frames;
  std::vector<Branch> branches;
  std::map<std::string, int> frame_index;  ///< row name -> frame
};

/// Row `row` of branch b as a frame whose parent is frame `parent`.
DhFrame scaleRow(const DhRowDescription& row, int b, int parent, double L) {
  DhFrame f;
  f.name = row.name;
  f.type = row.type;
  f.parent = parent;
  f.branch = b;
  f.theta_rad = row.theta;
  f.d_m = row.d * L;
  f.a_m = row.a * L;
  f.alpha_rad = row.alpha;
  const double limit_scale = row.type == JointType::Prismatic ? L : 1.0;
  f.lower = row.lower * limit_scale;
  f.upper = row.upper * limit_scale;
  f.neutral = row.neutral * limit_scale;
  f.stiffness = row.stiffness;
  return f;
}

ScaledTree scaleTree(const AvatarDescription& description, double L) {
  const std::string& src = description.source;
  ScaledTree tree;
  std::vector<DhFrame>& frames = tree.frames;
  std::vector<Branch>& branches = tree.branches;
  std::map<std::string, int>& frame_index = tree.frame_index;
  int dof = 0;
  for (size_t b = 0; b < description.branches.size(); ++b) {
    const BranchDescription& bd = description.branches[b];
    const std::string field = "branches[" + std::to_string(b) + "] (" + bd.name + ")";
    for (const Branch& other : branches) {
      if (other.name == bd.name)
        fail(src, field + ".name", "duplicate branch name '" + bd.name + "'");
    }
    Branch branch;
    branch.name = bd.name;
    if (bd.parent == "ground") {
      branch.parent_frame = -1;
    } else {
      auto it = frame_index.find(bd.parent);
      if (it == frame_index.end()) {
        fail(src, field + ".parent",
             "unknown parent '" + bd.parent + "' (a row of an earlier branch, or 'ground')");
      }
      branch.parent_frame = it->second;
    }
    int parent = branch.parent_frame;
    for (size_t r = 0; r < bd.rows.size(); ++r) {
      const DhRowDescription& row = bd.rows[r];
      const std::string rfield = field + ".rows[" + std::to_string(r) + "] (" + row.name + ")";
      if (row.name == "ground" || frame_index.count(row.name)) {
        fail(src, rfield + ".name", "duplicate row name '" + row.name + "'");
      }
      DhFrame f = scaleRow(row, static_cast<int>(b), parent, L);
      if (row.type != JointType::Fixed) {
        f.dof = dof++;
        ++branch.numDofs;
      }
      parent = static_cast<int>(frames.size());
      frame_index[row.name] = parent;
      branch.frames.push_back(parent);
      frames.push_back(f);
    }
    branches.push_back(std::move(branch));
  }
  return tree;
}

/// de Leva masses are normalized so that all segments sum to the body mass exactly: the sum of
/// the de Leva segments' mass fractions (x share) and the mass left to them, kg.
struct DeLevaShare {
  double fraction_total = 0.0;
  double mass_kg = 0.0;
};

DeLevaShare deLevaShare(const AvatarDescription& description, const BodyDimensions& body,
                        double M) {
  const std::string& src = description.source;
  double deleva_total = 0.0, explicit_total = 0.0;
  for (size_t s = 0; s < description.segments.size(); ++s) {
    const SegmentDescription& sd = description.segments[s];
    const std::string field = "segments[" + std::to_string(s) + "] (" + sd.name + ")";
    if (sd.deleva.empty()) {
      explicit_total += sd.mass * M;
      continue;
    }
    try {
      deleva_total += deLeva1996(sd.deleva, body.sex).mass * sd.share;
    } catch (const std::invalid_argument&) {
      std::string known;
      for (const std::string& n : deLeva1996Segments()) known += (known.empty() ? "" : ", ") + n;
      fail(src, field + ".deleva",
           "unknown de Leva segment '" + sd.deleva + "' (known: " + known + ")");
    }
  }
  const double deleva_mass = body.mass_kg - explicit_total;
  if (deleva_total > 0.0 && deleva_mass <= 0.0) {
    std::ostringstream os;
    os << "explicit segment masses (" << explicit_total << " kg) leave nothing of the body mass ("
       << body.mass_kg << " kg) for the de Leva segments";
    fail(src, "segments", os.str());
  }
  return {deleva_total, deleva_mass};
}

/// Segment s of the description on the scaled tree: explicit mass properties times M and L, or
/// de Leva's for the body's sex (a cylinder's when asked for).
Segment scaleSegment(const AvatarDescription& description, size_t s, const BodyDimensions& body,
                     const std::map<std::string, int>& frame_index, double L, double M,
                     const DeLevaShare& deleva) {
  const std::string& src = description.source;
  const SegmentDescription& sd = description.segments[s];
  const std::string field = "segments[" + std::to_string(s) + "] (" + sd.name + ")";
  auto it = frame_index.find(sd.frame);
  if (it == frame_index.end()) fail(src, field + ".frame", "unknown frame '" + sd.frame + "'");
  Segment seg;
  seg.name = sd.name;
  seg.frame = it->second;
  seg.proximal_m = sd.proximal * L;
  seg.distal_m = sd.distal * L;
  const double length = seg.length_m();
  const Eigen::Vector3d e_long = length > 0.0
                                     ? Eigen::Vector3d((seg.distal_m - seg.proximal_m) / length)
                                     : Eigen::Vector3d::UnitZ();
  if (sd.deleva.empty()) {
    seg.mass_kg = sd.mass * M;
    seg.com_m = sd.com * L;
    seg.inertia_kg_m2 = sd.inertia * (M * L * L);
    seg.radius_m = sd.radius * L;
  } else {
    const SegmentInertiaFractions& f = deLeva1996(sd.deleva, body.sex);
    seg.mass_kg = deleva.mass_kg * f.mass * sd.share / deleva.fraction_total;
    if (sd.cylinder) {
      seg.com_m = 0.5 * (seg.proximal_m + seg.distal_m);
      seg.radius_m = cylinderRadius(seg.mass_kg, length);
      seg.inertia_kg_m2 = cylinderInertia(seg.mass_kg, length, seg.radius_m, e_long);
    } else {
      const Eigen::Vector3d ml = sd.mediolateral - sd.mediolateral.dot(e_long) * e_long;
      if (ml.norm() < 1e-6 * std::max(1.0, sd.mediolateral.norm())) {
        fail(src, field + ".mediolateral", "must not be parallel to the segment's long axis");
      }
      seg.com_m = seg.proximal_m + f.com * (seg.distal_m - seg.proximal_m);
      seg.inertia_kg_m2 = deLevaInertia(f, seg.mass_kg, length, e_long, ml.normalized());
      seg.radius_m = cylinderRadius(seg.mass_kg, length);
    }
  }
  return seg;
}

std::vector<Point> scalePoints(const AvatarDescription& description,
                               const std::map<std::string, int>& frame_index, double L) {
  std::vector<Point> points;
  for (size_t p = 0; p < description.points.size(); ++p) {
    const PointDescription& pd = description.points[p];
    auto it = frame_index.find(pd.frame);
    if (it == frame_index.end()) {
      fail(description.source, "points[" + std::to_string(p) + "] (" + pd.name + ").frame",
           "unknown frame '" + pd.frame + "'");
    }
    points.push_back({pd.name, it->second, pd.position * L});
  }
  return points;
}

}  // namespace

AvatarModel scaleAvatar(const AvatarDescription& description,
                        const std::optional<BodyDimensions>& body_in) {
  const BodyDimensions body = bodyToScaleTo(description, body_in);
  const double L = description.length_unit == LengthUnit::Stature ? body.stature_m : 1.0;
  const double M = description.mass_unit == MassUnit::BodyMass ? body.mass_kg : 1.0;
  ScaledTree tree = scaleTree(description, L);
  const DeLevaShare deleva = deLevaShare(description, body, M);
  std::vector<Segment> segments;
  for (size_t s = 0; s < description.segments.size(); ++s)
    segments.push_back(scaleSegment(description, s, body, tree.frame_index, L, M, deleva));
  std::vector<Point> points = scalePoints(description, tree.frame_index, L);
  return AvatarModel(description.source, body, std::move(tree.frames), std::move(segments),
                     std::move(points), std::move(tree.branches));
}

}  // namespace dhsim::models
