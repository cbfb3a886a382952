#include "models/joint_strength.h"

#include "models/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <utility>

namespace dhsim::models {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Anderson, Madigan & Nussbaum 2007, Table 3, young men (18-25 y), with the young women's C1.
// clang-format off
const std::vector<AndersonRow> kAndersonRows = {
  //                        C1     C2     C3     C4     C5     C6
  //                              B1      k1      B2      k2  women C1
  {"hip_extension",         .161,  .958,  .932, 1.578, 3.190,  .242,
                              -1.21, -6.351,   .476,   5.91,  .181},
  {"hip_flexion",           .113,  .738, -.214, 2.095, 4.267,  .218,
                               1.21, -6.351,  -.476,   5.91,  .127},
  {"knee_extension",        .163, 1.258, 1.133, 1.517, 3.952,  .095,
                                  0,      0,  -6.25, -4.521,  .159},
  {"knee_flexion",          .087,  .869,  .522, 2.008, 5.233,  .304,
                                  0,      0,   6.25, -4.521,  .080},
  {"ankle_plantarflexion",  .095, 1.391,  .408,  .987, 3.558,  .295,
                           -.000578, -5.819,   .967,   6.09,  .104},
  {"ankle_dorsiflexion",    .033, 1.510, -.187,  .699, 1.940,  .828,
                            .000578, -5.819,  -.967,   6.09,  .027},
};
// clang-format on

std::string str(double value) {
  std::ostringstream os;
  os.precision(12);
  os << value;
  return os.str();
}

/// Glob match: '*' any sequence (also empty), '?' any one character.
bool globMatch(const std::string& pattern, const std::string& text) {
  size_t p = 0, t = 0, star = std::string::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool isPattern(const std::string& text) {
  return text.find_first_of("*?") != std::string::npos;
}

using Reader = YamlReader<JointStrengthFileError>;

struct VelocityShape {
  double c4 = 0.0, c5 = 0.0, c6 = 0.0;
};

/// A direction's curve as written in the file, before scaling to the body.
struct CurveSpec {
  std::string field;
  const AndersonRow* anderson = nullptr;
  double peak_Nm = 0.0;  ///< generic: for the reference male body
  double peak_angle_rad = 0.0, width = 0.0, angle_floor = 0.0;
  VelocityShape velocity;
  std::string source;
};

CurveSpec readCurve(const Reader& reader, const YAML::Node& node, const std::string& field,
                    double default_floor, const VelocityShape& default_velocity) {
  reader.checkKeys(node, field, {"anderson", "generic", "angle_floor"});
  CurveSpec spec;
  spec.field = field;
  spec.angle_floor = default_floor;
  const YAML::Node anderson = node["anderson"], generic = node["generic"];
  if (bool(anderson) == bool(generic)) {
    reader.fail(field, "expected exactly one of 'anderson: <row>' or 'generic: {...}'");
  }
  if (YAML::Node floor = node["angle_floor"]) {
    spec.angle_floor = reader.fraction(floor, field + ".angle_floor");
  }
  if (anderson) {
    const std::string row = reader.text(anderson, field + ".anderson");
    for (const AndersonRow& r : anderson2007Rows()) {
      if (row == r.name) spec.anderson = &r;
    }
    if (!spec.anderson) {
      std::string known;
      for (const AndersonRow& r : anderson2007Rows())
        known += std::string(known.empty() ? "" : ", ") + r.name;
      reader.fail(field + ".anderson", "unknown Anderson row '" + row + "' (known: " + known + ")");
    }
    const AndersonRow& r = *spec.anderson;
    spec.peak_angle_rad = r.c3_rad;
    spec.width = r.c2;
    spec.velocity = {r.c4_rad_s, r.c5_rad_s, r.c6_s_rad};
    spec.source = "Anderson et al. 2007";
    return spec;
  }
  const std::string g = field + ".generic";
  reader.checkKeys(generic, g, {"peak_Nm", "peak_angle_deg", "width", "source", "c4", "c5", "c6"});
  spec.peak_Nm = reader.positive(reader.child(generic, g, "peak_Nm", true), g + ".peak_Nm");
  spec.peak_angle_rad = kDegree * reader.number(reader.child(generic, g, "peak_angle_deg", true),
                                                g + ".peak_angle_deg");
  spec.width = reader.positive(reader.child(generic, g, "width", true), g + ".width");
  spec.source = reader.text(reader.child(generic, g, "source", true), g + ".source");
  if (spec.source.empty()) reader.fail(g + ".source", "must name where the numbers came from");
  spec.velocity = default_velocity;
  if (YAML::Node c = generic["c4"]) spec.velocity.c4 = reader.positive(c, g + ".c4");
  if (YAML::Node c = generic["c5"]) spec.velocity.c5 = reader.positive(c, g + ".c5");
  if (YAML::Node c = generic["c6"]) spec.velocity.c6 = reader.number(c, g + ".c6");
  return spec;
}

/// The settings of a strength file other than its entries.
struct StrengthFileHeader {
  double ref_mass = 0.0;     ///< reference body of the generic peaks, kg
  double ref_stature = 0.0;  ///< m
  double female_ratio = 1.0;
  double default_floor = 0.0;  ///< angle floor of the curves that give none
  VelocityShape velocity;      ///< of the generic curves that give none
};

YAML::Node loadStrengthFile(const Reader& reader, const std::string& strength_file) {
  YAML::Node root;
  try {
    root = loadYamlFile(strength_file);
  } catch (const YAML::BadFile&) {
    reader.fail("file", "cannot be read");
  } catch (const YAML::Exception& e) {
    reader.fail("file", std::string("not valid YAML: ") + e.what());
  }
  return root;
}

StrengthFileHeader readStrengthFileHeader(const Reader& reader, const YAML::Node& root) {
  StrengthFileHeader h;
  reader.checkKeys(root, "(top)",
                   {"format", "name", "reference_body", "female_ratio", "angle_floor",
                    "generic_velocity", "dofs"});
  const std::string format = reader.text(reader.child(root, "(top)", "format", true), "format");
  if (format != "dhsim-joint-strength") {
    reader.fail("format", "'" + format + "': expected 'dhsim-joint-strength'");
  }
  const YAML::Node ref = reader.child(root, "(top)", "reference_body", true);
  reader.checkKeys(ref, "reference_body", {"mass_kg", "stature_m"});
  h.ref_mass = reader.positive(reader.child(ref, "reference_body", "mass_kg", true),
                               "reference_body.mass_kg");
  h.ref_stature = reader.positive(reader.child(ref, "reference_body", "stature_m", true),
                                  "reference_body.stature_m");
  h.female_ratio =
      reader.positive(reader.child(root, "(top)", "female_ratio", true), "female_ratio");
  h.default_floor =
      reader.fraction(reader.child(root, "(top)", "angle_floor", true), "angle_floor");
  const YAML::Node gv = reader.child(root, "(top)", "generic_velocity", true);
  reader.checkKeys(gv, "generic_velocity", {"c4", "c5", "c6"});
  VelocityShape& velocity = h.velocity;
  velocity.c4 =
      reader.positive(reader.child(gv, "generic_velocity", "c4", true), "generic_velocity.c4");
  velocity.c5 =
      reader.positive(reader.child(gv, "generic_velocity", "c5", true), "generic_velocity.c5");
  velocity.c6 =
      reader.number(reader.child(gv, "generic_velocity", "c6", true), "generic_velocity.c6");
  try {
    StrengthCurve("generic_velocity", 1.0, 0.0, 1.0, 1.0, velocity.c4, velocity.c5, velocity.c6);
  } catch (const std::invalid_argument& e) {
    reader.fail("generic_velocity", e.what());
  }
  return h;
}

/// Which entry covers a DOF: an exact name beats a pattern; two of a kind are ambiguous.
struct Assignment {
  int entry = -1;
  bool exact = false;
  std::string pattern;
};

/// The entries of a strength file (each a positive and a negative curve) and the entry that
/// covers each DOF.
struct StrengthEntries {
  std::vector<std::pair<CurveSpec, CurveSpec>> specs;
  std::vector<Assignment> assigned;  ///< per DOF
};

/// The DOF name patterns of entry `field`.
std::vector<std::string> readMatchPatterns(const Reader& reader, const YAML::Node& entry,
                                           const std::string& field) {
  const YAML::Node match = reader.child(entry, field, "match", true);
  std::vector<std::string> patterns;
  if (match.IsSequence()) {
    for (size_t j = 0; j < match.size(); ++j) {
      patterns.push_back(reader.text(match[j], field + ".match[" + std::to_string(j) + "]"));
    }
  } else {
    patterns.push_back(reader.text(match, field + ".match"));
  }
  if (patterns.empty()) reader.fail(field + ".match", "no pattern");
  return patterns;
}

/// Reads the entries under "dofs" and assigns them to the actuated DOFs (names[k], actuated[k])
/// of model `model_source`.
StrengthEntries readStrengthEntries(const Reader& reader, const YAML::Node& root,
                                    const StrengthFileHeader& header,
                                    const std::vector<std::string>& names,
                                    const std::vector<bool>& actuated,
                                    const std::string& model_source) {
  const int n = static_cast<int>(names.size());
  const double default_floor = header.default_floor;
  const VelocityShape& velocity = header.velocity;
  StrengthEntries out;
  std::vector<Assignment>& assigned = out.assigned;
  std::vector<std::pair<CurveSpec, CurveSpec>>& specs = out.specs;
  assigned.resize(n);
  const YAML::Node entries = reader.child(root, "(top)", "dofs", true);
  if (!entries.IsSequence()) reader.fail("dofs", "expected a list of entries");
  for (size_t i = 0; i < entries.size(); ++i) {
    const YAML::Node entry = entries[i];
    std::string field = "dofs[" + std::to_string(i) + "]";
    reader.checkKeys(entry, field, {"match", "positive", "negative", "optional", "note"});
    const std::vector<std::string> patterns = readMatchPatterns(reader, entry, field);
    field += " (" + patterns.front() + (patterns.size() > 1 ? ", ..." : "") + ")";
    const bool optional =
        entry["optional"] ? reader.boolean(entry["optional"], field + ".optional") : false;
    const int index = static_cast<int>(specs.size());
    specs.emplace_back(readCurve(reader, reader.child(entry, field, "positive", true),
                                 field + ".positive", default_floor, velocity),
                       readCurve(reader, reader.child(entry, field, "negative", true),
                                 field + ".negative", default_floor, velocity));
    for (const std::string& pattern : patterns) {
      const bool exact = !isPattern(pattern);
      int matched = 0;
      for (int k = 0; k < n; ++k) {
        if (!actuated[k] || !globMatch(pattern, names[k])) continue;
        ++matched;
        Assignment& a = assigned[k];
        if (a.entry >= 0 && a.exact == exact) {
          reader.fail(field + ".match", "'" + pattern + "' and '" + a.pattern + "' of dofs[" +
                                            std::to_string(a.entry) + "] both match DOF '" +
                                            names[k] + "'");
        }
        if (a.entry < 0 || exact) a = {index, exact, pattern};
      }
      if (matched == 0 && !optional) {
        reader.fail(field + ".match",
                    "'" + pattern + "' matches no actuated DOF of model '" + model_source + "'");
      }
    }
  }
  return out;
}

/// The curve of `spec` for the body: Anderson's peak C1 (the women's for a female body) x m g h
/// (mgh, N m), a generic peak x generic_scale.
StrengthCurve buildCurve(const Reader& reader, const CurveSpec& spec, bool female, double mgh,
                         double generic_scale) {
  try {
    if (spec.anderson) {
      const AndersonRow& r = *spec.anderson;
      return StrengthCurve(std::string("anderson ") + r.name, (female ? r.c1_female : r.c1) * mgh,
                           r.c3_rad, r.c2, spec.angle_floor, r.c4_rad_s, r.c5_rad_s, r.c6_s_rad);
    }
    return StrengthCurve("generic (" + spec.source + ")", spec.peak_Nm * generic_scale,
                         spec.peak_angle_rad, spec.width, spec.angle_floor, spec.velocity.c4,
                         spec.velocity.c5, spec.velocity.c6);
  } catch (const std::invalid_argument& e) {
    reader.fail(spec.field, e.what());
  }
}

}  // namespace

const std::vector<AndersonRow>& anderson2007Rows() {
  return kAndersonRows;
}

const AndersonRow& anderson2007Row(const std::string& name) {
  for (const AndersonRow& row : kAndersonRows) {
    if (name == row.name) return row;
  }
  throw std::invalid_argument("Anderson 2007 row '" + name + "' is unknown");
}

double andersonVelocityFactor(double omega, double c4, double c5, double c6) {
  const double a = 2.0 * c4 * c5;
  if (omega >= 0.0) return (a + omega * (c5 - 3.0 * c4)) / (a + omega * (2.0 * c5 - 4.0 * c4));
  return (1.0 - c6 * omega) * (a - omega * (c5 - 3.0 * c4)) / (a - omega * (2.0 * c5 - 4.0 * c4));
}

double andersonPassiveExpression(const AndersonRow& row, double theta) {
  return row.b1 * std::exp(row.k1 * theta) + row.b2 * std::exp(row.k2 * theta);
}

StrengthCurve::StrengthCurve(std::string label, double peak_Nm, double peak_angle_rad, double width,
                             double angle_floor, double c4, double c5, double c6)
    : label_(std::move(label)),
      peak_Nm_(peak_Nm),
      peak_angle_rad_(peak_angle_rad),
      width_(width),
      angle_floor_(angle_floor),
      c4_(c4),
      c5_(c5),
      c6_(c6) {
  auto bad = [&](const std::string& name, double value, const std::string& requirement) {
    throw std::invalid_argument("strength curve '" + label_ + "': " + name + " = " + str(value) +
                                ": " + requirement);
  };
  if (!(std::isfinite(peak_Nm) && peak_Nm > 0.0)) bad("peak (N m)", peak_Nm, "must be > 0");
  if (!std::isfinite(peak_angle_rad)) bad("peak angle (rad)", peak_angle_rad, "must be finite");
  if (!(std::isfinite(width) && width > 0.0)) bad("width C2 (1/rad)", width, "must be > 0");
  if (!(angle_floor > 0.0 && angle_floor <= 1.0)) bad("angle floor", angle_floor, "not in (0, 1]");
  if (!(std::isfinite(c4) && c4 > 0.0)) bad("C4 (rad/s)", c4, "must be > 0");
  if (!(std::isfinite(c5) && c5 > c4)) bad("C5 (rad/s)", c5, "must exceed C4 = " + str(c4));
  if (!(std::isfinite(c6) && c6 >= 0.0)) bad("C6 (s/rad)", c6, "must be >= 0");
  cutoff_ = std::acos(angle_floor);
  a_ = 2.0 * c4 * c5;
  b_ = c5 - 3.0 * c4;
  d_ = 2.0 * c5 - 4.0 * c4;
  // Concentric: (a + b w)/(a + d w) falls monotonically (its slope has the sign of b - d = c4 - c5)
  // and crosses zero at a/(-b) before any pole (a/(-d) is larger whenever c5 > c4).
  concentric_zero_ = b_ < 0.0 ? a_ / -b_ : std::numeric_limits<double>::infinity();
  // Eccentric, lengthening speed w = -omega: G(w) = (1 + c6 w)(a + b w)/(a + d w), whose slope has
  // the sign of N(w) = c6 b d w^2 + 2 c6 b a w + a (b - d + c6 a). Hold G at its first maximum.
  const double n0 = a_ * (b_ - d_ + c6 * a_);
  if (n0 <= 0.0) {
    eccentric_hold_speed_ = 0.0;
    eccentric_hold_factor_ = 1.0;
    return;
  }
  if (b_ >= 0.0) {
    bad("C5 (rad/s)", c5,
        "C5 >= 3 C4 = " + str(3.0 * c4) +
            " with this C6: the eccentric factor grows without bound");
  }
  const double n2 = c6 * b_ * d_, n1 = 2.0 * c6 * b_ * a_;
  double root = std::numeric_limits<double>::infinity();
  if (std::abs(n2) < 1e-14 * std::abs(n1)) {
    root = -n0 / n1;
  } else {
    const double disc = n1 * n1 - 4.0 * n2 * n0;
    if (disc >= 0.0) {
      const double q = -0.5 * (n1 + std::copysign(std::sqrt(disc), n1));
      for (double r : {q / n2, n0 / q}) {
        if (r > 0.0 && r < root) root = r;
      }
    }
  }
  if (!(root > 0.0 && std::isfinite(root)))
    bad("C6 (s/rad)", c6, "eccentric factor has no maximum");
  eccentric_hold_speed_ = root;
  eccentric_hold_factor_ = (1.0 + c6 * root) * (a_ + b_ * root) / (a_ + d_ * root);
}

double StrengthCurve::angleFactor(double theta, double* d_dtheta) const {
  if (d_dtheta) {
    const double x = width_ * (theta - peak_angle_rad_);
    *d_dtheta = std::abs(x) >= cutoff_ ? 0.0 : -width_ * std::sin(x);
  }
  return angleFactorAt(theta);
}

double StrengthCurve::velocityFactor(double omega, double* d_domega) const {
  if (d_domega) {
    const double w = std::abs(omega);
    if (omega >= 0.0 ? w >= concentric_zero_ : w >= eccentric_hold_speed_) {
      *d_domega = 0.0;
    } else {
      const double den = a_ + d_ * w, slope = a_ * (b_ - d_) / (den * den);
      // Eccentric: d/domega of (1 + c6 w) f(w) with w = -omega.
      *d_domega = omega >= 0.0 ? slope : -(c6_ * (a_ + b_ * w) / den + (1.0 + c6_ * w) * slope);
    }
  }
  return velocityFactorAt(omega);
}

double StrengthCurve::capacity(double theta, double omega, double* d_dtheta,
                               double* d_domega) const {
  double da = 0.0, dv = 0.0;
  const double a = angleFactor(theta, d_dtheta ? &da : nullptr);
  const double v = velocityFactor(omega, d_domega ? &dv : nullptr);
  if (d_dtheta) *d_dtheta = peak_Nm_ * da * v;
  if (d_domega) *d_domega = peak_Nm_ * a * dv;
  return peak_Nm_ * a * v;
}

std::string builtinJointStrengthPath() {
  return std::string(DHSIM_MODELS_DIR) + "/joint_strength.yaml";
}

JointStrength::JointStrength(const AvatarModel& model, const std::string& strength_file)
    : source_(strength_file) {
  const Reader reader(strength_file);
  const YAML::Node root = loadStrengthFile(reader, strength_file);
  const StrengthFileHeader header = readStrengthFileHeader(reader, root);

  const BodyDimensions& body = model.body();
  mgh_ = body.mass_kg * kStandardGravity_m_s2 * body.stature_m;
  if (!(std::isfinite(mgh_) && mgh_ > 0.0)) {
    throw JointStrengthFileError(strength_file + ": model '" + model.source() +
                                 "' has no body (mass " + str(body.mass_kg) + " kg, stature " +
                                 str(body.stature_m) + " m)");
  }
  const bool female = body.sex == Sex::Female;
  const double generic_scale = mgh_ /
                               (header.ref_mass * kStandardGravity_m_s2 * header.ref_stature) *
                               (female ? header.female_ratio : 1.0);

  const int n = model.numDofs();
  dofs_.resize(n);
  std::vector<std::string> names(n);
  std::vector<bool> actuated(n);
  for (int k = 0; k < n; ++k) {
    const DhFrame& frame = model.dof(k);
    dofs_[k].name = names[k] = frame.name;
    dofs_[k].actuated = actuated[k] = model.branches()[frame.branch].name != "global";
  }
  const StrengthEntries entries =
      readStrengthEntries(reader, root, header, names, actuated, model.source());
  for (int k = 0; k < n; ++k) {
    if (!dofs_[k].actuated) continue;
    if (entries.assigned[k].entry < 0) {
      reader.fail("dofs", "DOF '" + dofs_[k].name + "' of model '" + model.source() +
                              "' has no strength entry");
    }
    const auto& pair = entries.specs[entries.assigned[k].entry];
    dofs_[k].positive = buildCurve(reader, pair.first, female, mgh_, generic_scale);
    dofs_[k].negative = buildCurve(reader, pair.second, female, mgh_, generic_scale);
  }
}

const JointStrength::Dof& JointStrength::at(int dof, const char* function) const {
  if (dof < 0 || dof >= numDofs()) {
    throw std::out_of_range(std::string("JointStrength::") + function + ": DOF index " +
                            std::to_string(dof) + " outside [0, " + std::to_string(numDofs()) +
                            ")");
  }
  return dofs_[dof];
}

const std::string& JointStrength::dofName(int dof) const {
  return at(dof, "dofName").name;
}

bool JointStrength::isActuated(int dof) const {
  return at(dof, "isActuated").actuated;
}

const StrengthCurve& JointStrength::positiveCurve(int dof) const {
  const Dof& d = at(dof, "positiveCurve");
  if (!d.actuated) throw std::invalid_argument("DOF '" + d.name + "' is global: no strength");
  return d.positive;
}

const StrengthCurve& JointStrength::negativeCurve(int dof) const {
  const Dof& d = at(dof, "negativeCurve");
  if (!d.actuated) throw std::invalid_argument("DOF '" + d.name + "' is global: no strength");
  return d.negative;
}

double JointStrength::maxTorque(int dof, double q, double u) const {
  const Dof& d = at(dof, "maxTorque");
  return d.actuated ? d.scale * d.positive.capacity(q, u) : 0.0;
}

double JointStrength::minTorque(int dof, double q, double u) const {
  const Dof& d = at(dof, "minTorque");
  return d.actuated ? -d.scale * d.negative.capacity(q, -u) : 0.0;
}

void JointStrength::maxTorqueDerivatives(int dof, double q, double u, double& d_dq,
                                         double& d_du) const {
  const Dof& d = at(dof, "maxTorqueDerivatives");
  d_dq = d_du = 0.0;
  if (!d.actuated) return;
  d.positive.capacity(q, u, &d_dq, &d_du);
  d_dq *= d.scale;
  d_du *= d.scale;
}

void JointStrength::minTorqueDerivatives(int dof, double q, double u, double& d_dq,
                                         double& d_du) const {
  const Dof& d = at(dof, "minTorqueDerivatives");
  d_dq = d_du = 0.0;
  if (!d.actuated) return;
  double dc_dtheta = 0.0, dc_domega = 0.0;
  d.negative.capacity(q, -u, &dc_dtheta, &dc_domega);
  d_dq = -d.scale * dc_dtheta;
  d_du = d.scale * dc_domega;  // tau_min = -s T(q, -u): the two sign changes cancel
}

namespace {
void checkSize(const Eigen::VectorXd& v, int n, const char* function, const char* name) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("JointStrength::") + function + ": " + name +
                                " has dim " + std::to_string(v.size()) + ", expected " +
                                std::to_string(n));
  }
}
void fit(Eigen::VectorXd& v, int n) {
  if (v.size() != n) v.resize(n);
}
}  // namespace

void JointStrength::limits(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                           Eigen::VectorXd& tau_min, Eigen::VectorXd& tau_max) const {
  const int n = numDofs();
  checkSize(q, n, "limits", "q");
  checkSize(u, n, "limits", "u");
  fit(tau_min, n);
  fit(tau_max, n);
  for (int k = 0; k < n; ++k) {
    const Dof& d = dofs_[k];
    if (!d.actuated) {
      tau_min[k] = tau_max[k] = 0.0;
      continue;
    }
    tau_max[k] = d.scale * d.positive.capacity(q[k], u[k]);
    tau_min[k] = -d.scale * d.negative.capacity(q[k], -u[k]);
  }
}

void JointStrength::limitDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                     Eigen::VectorXd& dmin_dq, Eigen::VectorXd& dmin_du,
                                     Eigen::VectorXd& dmax_dq, Eigen::VectorXd& dmax_du) const {
  const int n = numDofs();
  checkSize(q, n, "limitDerivatives", "q");
  checkSize(u, n, "limitDerivatives", "u");
  fit(dmin_dq, n);
  fit(dmin_du, n);
  fit(dmax_dq, n);
  fit(dmax_du, n);
  for (int k = 0; k < n; ++k) {
    maxTorqueDerivatives(k, q[k], u[k], dmax_dq[k], dmax_du[k]);
    minTorqueDerivatives(k, q[k], u[k], dmin_dq[k], dmin_du[k]);
  }
}

void JointStrength::setScale(int dof, double scale) {
  const Dof& d = at(dof, "setScale");
  if (!(std::isfinite(scale) && scale >= 0.0)) {
    throw std::invalid_argument("JointStrength::setScale: DOF '" + d.name +
                                "': scale = " + str(scale) + " must be finite and >= 0");
  }
  dofs_[dof].scale = scale;
}

double JointStrength::scale(int dof) const {
  return at(dof, "scale").scale;
}

void JointStrength::setScaleAll(double scale) {
  if (!(std::isfinite(scale) && scale >= 0.0)) {
    throw std::invalid_argument("JointStrength::setScaleAll: scale = " + str(scale) +
                                " must be finite and >= 0 (all DOFs)");
  }
  for (Dof& d : dofs_) d.scale = scale;
}

}  // namespace dhsim::models
