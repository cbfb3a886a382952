#include "tests/engine/optimal_control/collocation_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace dhsim::test {

using models::DhFrame;
using models::JointType;

std::shared_ptr<const models::AvatarModel> oneDof(JointType type, bool horizontal_axis, double mass,
                                                  const Eigen::Vector3d& com,
                                                  const std::string& branch) {
  std::vector<DhFrame> frames;
  if (horizontal_axis)
    frames.push_back({"axis", JointType::Fixed, -1, 0, -1, 0, 0, 0, M_PI / 2, 0, 0, 0, 0});
  const int parent = horizontal_axis ? 0 : -1;
  frames.push_back({"joint", type, parent, 0, 0, 0, 0, 0, 0, -10.0, 10.0, 0.0, 0.0});
  models::Segment s;
  s.name = "body";
  s.frame = static_cast<int>(frames.size()) - 1;
  s.mass_kg = mass;
  s.com_m = com;
  s.inertia_kg_m2 = 1e-4 * Eigen::Matrix3d::Identity();
  s.distal_m = com;
  s.radius_m = 0.05;
  std::vector<int> ids;
  for (size_t i = 0; i < frames.size(); ++i) ids.push_back(static_cast<int>(i));
  return std::make_shared<const models::AvatarModel>(
      "one-dof test model", models::BodyDimensions{models::Sex::Male, 1.7, 70.0}, frames,
      std::vector<models::Segment>{s},
      std::vector<models::Point>{{"mass", static_cast<int>(frames.size()) - 1, com}},
      std::vector<models::Branch>{{branch, -1, ids, 1}});
}

std::shared_ptr<const models::AvatarModel> unitMassSlider(const std::string& branch) {
  return oneDof(JointType::Prismatic, false, 1.0, Eigen::Vector3d::Zero(), branch);
}

engine::AvatarSystemOptions noGravity() {
  engine::AvatarSystemOptions o;
  o.gravity = false;
  return o;
}

void expectEntriesMatch(const Eigen::MatrixXd& given, const Eigen::MatrixXd& numeric,
                        double relative, double absolute, const std::string& label) {
  ASSERT_EQ(given.rows(), numeric.rows()) << label;
  ASSERT_EQ(given.cols(), numeric.cols()) << label;
  const Eigen::ArrayXXd error =
      (given - numeric).array().abs() / (absolute + relative * numeric.array().abs());
  Eigen::Index r = 0, c = 0;
  const double worst = error.size() > 0 ? error.maxCoeff(&r, &c) : 0.0;
  EXPECT_LE(worst, 1.0) << label << ": entry (" << r << ", " << c << ") is " << given(r, c)
                        << ", differences give " << numeric(r, c) << " (" << (error > 1.0).count()
                        << " entries beyond " << relative << " relative + " << absolute
                        << " absolute)";
}

void expectJacobianMatches(engine::NlpProblem& nlp, const std::string& label, Eigen::VectorXd x) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  if (x.size() == 0) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    x.resize(n);
    for (int i = 0; i < n; ++i) x[i] = unit(rng);
  }
  std::vector<int> rows, cols;
  nlp.jacobianPattern(rows, cols);
  std::vector<double> values(rows.size());
  nlp.jacobianValues(x.data(), values.data());
  Eigen::MatrixXd given = Eigen::MatrixXd::Zero(m, n), numeric(m, n);
  for (size_t k = 0; k < rows.size(); ++k) given(rows[k], cols[k]) += values[k];
  Eigen::VectorXd gp(m), gm(m);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += 1e-6;
    xm[j] -= 1e-6;
    nlp.constraints(xp.data(), gp.data());
    nlp.constraints(xm.data(), gm.data());
    numeric.col(j) = (gp - gm) / 2e-6;
  }
  expectEntriesMatch(given, numeric, 1e-6, 1e-6, label);
  int outside = 0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      if (given(i, j) == 0.0 && std::abs(numeric(i, j)) >= 1e-6 && ++outside < 5) {
        ADD_FAILURE() << label << ": d g[" << i << "] / d x[" << j << "] = " << numeric(i, j)
                      << " outside the pattern";
      }
    }
  }
}

void expectGradientMatches(engine::NlpProblem& nlp, const Eigen::VectorXd& x,
                           const std::string& label, double tolerance) {
  const int n = nlp.numVariables();
  Eigen::VectorXd grad(n);
  nlp.objectiveGradient(x.data(), grad.data());
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    const double h = 1e-6 * (1.0 + std::abs(x[i]));
    xp[i] += h;
    xm[i] -= h;
    const double numeric = (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * h);
    EXPECT_NEAR(grad[i], numeric, tolerance * std::max(1.0, std::abs(numeric)))
        << label << ": variable " << i;
  }
}

Eigen::MatrixXd hessianOf(engine::NlpProblem& nlp, const Eigen::VectorXd& x, double sigma,
                          const Eigen::VectorXd& lambda) {
  std::vector<int> rows, cols;
  nlp.hessianPattern(rows, cols);
  std::vector<double> values(rows.size());
  nlp.hessianValues(x.data(), sigma, lambda.data(), values.data());
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nlp.numVariables(), nlp.numVariables());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_GE(rows[k], cols[k]);
    h(rows[k], cols[k]) += values[k];
    if (rows[k] != cols[k]) h(cols[k], rows[k]) += values[k];
  }
  return h;
}

namespace {

/// Central differences along x[variable] (step `step` (1 + |x[variable]|)) of
/// sigma grad f + J^T lambda: one column of the Hessian of the Lagrangian, not symmetrized.
Eigen::VectorXd lagrangianGradientDifference(engine::NlpProblem& nlp, const Eigen::VectorXd& x,
                                             double sigma, const Eigen::VectorXd& lambda,
                                             int variable, double step) {
  const int n = nlp.numVariables();
  std::vector<int> rows, cols;
  nlp.jacobianPattern(rows, cols);
  auto gradient = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g(n);
    nlp.objectiveGradient(at.data(), g.data());
    g *= sigma;
    std::vector<double> values(rows.size());
    nlp.jacobianValues(at.data(), values.data());
    for (size_t k = 0; k < rows.size(); ++k) g[cols[k]] += lambda[rows[k]] * values[k];
    return g;
  };
  const double h = step * (1.0 + std::abs(x[variable]));
  Eigen::VectorXd xp = x, xm = x;
  xp[variable] += h;
  xm[variable] -= h;
  return (gradient(xp) - gradient(xm)) / (2.0 * h);
}

}  // namespace

Eigen::MatrixXd lagrangianHessianByDifferences(engine::NlpProblem& nlp, const Eigen::VectorXd& x,
                                               double sigma, const Eigen::VectorXd& lambda,
                                               double step) {
  const int n = nlp.numVariables();
  Eigen::MatrixXd h(n, n);
  for (int i = 0; i < n; ++i)
    h.col(i) = lagrangianGradientDifference(nlp, x, sigma, lambda, i, step);
  return 0.5 * (h + h.transpose());
}

Eigen::MatrixXd freeTimeLagrangianHessianByDifferences(engine::NlpProblem& nlp,
                                                       const Eigen::VectorXd& x, double sigma,
                                                       const Eigen::VectorXd& lambda, double step) {
  Eigen::MatrixXd h = lagrangianHessianByDifferences(nlp, x, sigma, lambda, step);
  const int t = static_cast<int>(x.size()) - 1;
  const Eigen::VectorXd by_T = lagrangianGradientDifference(nlp, x, sigma, lambda, t, 1e-3);
  h.row(t) = by_T.transpose();
  h.col(t) = by_T;
  return h;
}

}  // namespace dhsim::test
