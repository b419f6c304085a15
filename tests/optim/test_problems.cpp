#include "tests/optim/test_problems.hpp"

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace holzer::optim::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

class LinearProblem final : public LeastSquaresProblem {
 public:
  explicit LinearProblem(const LinearData& data) : data_(data) {}
  const std::vector<Parameter>& parameters() const override { return data_.parameters; }
  int NumResiduals() const override { return static_cast<int>(data_.A.rows()); }
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string*) const override {
    r = (data_.A * x - data_.y) / data_.sigma;
    return true;
  }
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* error) const override {
    J = data_.A / data_.sigma;
    return Residuals(x, r, error);
  }

 private:
  LinearData data_;
};

struct SinusoidResiduals {
  Eigen::VectorXd t;
  Eigen::VectorXd y;
  double sigma = 1.0;

  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>& p, Eigen::Matrix<T, -1, 1>& r) const {
    using std::cos;
    using std::exp;
    using std::sin;
    for (Eigen::Index i = 0; i < t.size(); ++i) {
      const T decay = exp(-p(2) * t(i));
      const T phase = p(3) * t(i);
      const T model = decay * (p(0) * cos(phase) + p(1) * sin(phase));
      r(i) = (model - y(i)) / sigma;
    }
    return true;
  }
};

struct RosenbrockResiduals {
  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>& x, Eigen::Matrix<T, -1, 1>& r) const {
    r(0) = 10.0 * (x(1) - x(0) * x(0));
    r(1) = 1.0 - x(0);
    return true;
  }
};

std::vector<Parameter> RosenbrockParameters(double x0_upper) {
  return {Parameter{"x0", -1.2, -2.0, x0_upper, 1.0}, Parameter{"x1", 1.0, -kInf, kInf, 1.0}};
}

class FailingProblem final : public LeastSquaresProblem {
 public:
  FailingProblem(FailureMode mode, int healthy_calls)
      : mode_(mode), healthy_calls_(healthy_calls), healthy_(RosenbrockParameters(kInf), 2) {}
  const std::vector<Parameter>& parameters() const override { return healthy_.parameters(); }
  int NumResiduals() const override { return 2; }
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string* error) const override {
    if (Healthy()) return healthy_.Residuals(x, r, error);
    return Fail(r, error);
  }
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* error) const override {
    if (Healthy()) return healthy_.Jacobian(x, r, J, error);
    J.setZero(2, 2);
    return Fail(r, error);
  }

 private:
  bool Healthy() const { return calls_++ < healthy_calls_; }
  bool Fail(Eigen::VectorXd& r, std::string* error) const {
    switch (mode_) {
      case FailureMode::kThrowStd:
        throw std::runtime_error("model blew up");
      case FailureMode::kThrowUnknown:
        throw 42;
      case FailureMode::kReturnFalse:
        if (error != nullptr) *error = "cannot evaluate here";
        return false;
      case FailureMode::kNonFinite:
        r = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::quiet_NaN());
        return true;
    }
    return false;
  }

  FailureMode mode_;
  int healthy_calls_;
  mutable int calls_ = 0;
  ScalarResidualProblem<RosenbrockResiduals> healthy_;
};

struct CoupledResiduals {
  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>& x, Eigen::Matrix<T, -1, 1>& r) const {
    using std::cos;
    using std::exp;
    using std::pow;
    using std::sin;
    using std::sqrt;
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i) {
      const int j = (i + 7) % n;
      const int k = (3 * i + 1) % n;
      const T a = sin(x(i)) * exp(0.1 * x(j));
      const T b = x(k) * x(k) * cos(x(j));
      const T c = sqrt(1.0 + x(i) * x(i));
      r(i) = a + b - c;
    }
    T weighted{0};
    for (int i = 0; i < n; ++i) weighted += (i + 1.0) * x(i);
    r(n) = T(1.0);  // does not depend on x: empty derivative vector
    r(n + 1) = weighted;
    r(n + 2) = pow(x(0) * x(0) + 1.0, 1.5);
    r(n + 3) = x(n - 1) * x(0) / (2.0 + cos(x(n / 2)));
    return true;
  }
};

}  // namespace

double GaussianNoise::Uniform() { return (static_cast<double>(engine_()) + 0.5) / 4294967296.0; }

double GaussianNoise::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(Uniform()));
  const double angle = 2.0 * kPi * Uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

LinearData MakeLinearData(std::uint32_t seed) {
  constexpr int kM = 30;
  LinearData data;
  data.sigma = 0.1;
  data.A.resize(kM, 3);
  const Eigen::Vector3d truth(2e3, -3.0, 5e-3);
  GaussianNoise noise(seed);
  data.y.resize(kM);
  for (int i = 0; i < kM; ++i) {
    const double t = static_cast<double>(i) / (kM - 1);
    data.A.row(i) << 1e-3, t, 100.0 * t * t;
    data.y(i) = data.A.row(i).dot(truth) + data.sigma * noise.Next();
  }
  data.parameters = {Parameter{"c0", 1e3, -kInf, kInf, 1e3}, Parameter{"c1", 0.0, -kInf, kInf, 1.0},
                     Parameter{"c2", 0.0, -kInf, kInf, 1e-2}};
  // Closed form by QR of the whitened, column-equilibrated design: A_w D = Q R,
  // x* = D R^-1 Q^T y_w, C = D R^-1 R^-T D.
  const Eigen::MatrixXd aw = data.A / data.sigma;
  const Eigen::VectorXd yw = data.y / data.sigma;
  const Eigen::VectorXd d = aw.colwise().norm().cwiseInverse().transpose();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(aw * d.asDiagonal());
  const Eigen::MatrixXd r = qr.matrixQR().topRows(3).triangularView<Eigen::Upper>();
  const Eigen::VectorXd qty = (qr.householderQ().transpose() * yw).head(3);
  const Eigen::MatrixXd r_inverse =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(3, 3));
  data.solution = d.asDiagonal() * (r_inverse * qty);
  data.covariance = d.asDiagonal() * r_inverse * r_inverse.transpose() * d.asDiagonal();
  return data;
}

std::unique_ptr<LeastSquaresProblem> MakeLinearProblem(const LinearData& data) {
  return std::make_unique<LinearProblem>(data);
}

SinusoidData MakeSinusoidData(std::uint32_t seed) {
  constexpr int kM = 80;
  SinusoidData data;
  data.sigma = 0.02;
  data.truth = Eigen::Vector4d(1.0, 0.5, 0.3, 2.0);
  data.t = Eigen::VectorXd::LinSpaced(kM, 0.0, 8.0);
  SinusoidResiduals exact{data.t, Eigen::VectorXd::Zero(kM), 1.0};
  Eigen::VectorXd model(kM);
  exact(Eigen::VectorXd(data.truth), model);
  GaussianNoise noise(seed);
  data.y.resize(kM);
  for (int i = 0; i < kM; ++i) data.y(i) = model(i) + data.sigma * noise.Next();
  data.parameters = {Parameter{"A", 0.8, -kInf, kInf, 1.0}, Parameter{"B", 0.3, -kInf, kInf, 1.0},
                     Parameter{"b", 0.2, 0.0, kInf, 0.1}, Parameter{"w", 1.9, 0.1, kInf, 1.0}};
  return data;
}

std::unique_ptr<LeastSquaresProblem> MakeSinusoidProblem(const SinusoidData& data) {
  return std::make_unique<ScalarResidualProblem<SinusoidResiduals>>(
      data.parameters, static_cast<int>(data.t.size()),
      SinusoidResiduals{data.t, data.y, data.sigma});
}

std::unique_ptr<LeastSquaresProblem> MakeRosenbrockProblem(double x0_upper) {
  return std::make_unique<ScalarResidualProblem<RosenbrockResiduals>>(
      RosenbrockParameters(x0_upper), 2);
}

std::unique_ptr<LeastSquaresProblem> MakeFailingProblem(FailureMode mode, int healthy_calls) {
  return std::make_unique<FailingProblem>(mode, healthy_calls);
}

std::unique_ptr<LeastSquaresProblem> MakeCoupledProblem(int n) {
  // x_0 tiny, the others spread over [-2, 2].
  std::vector<Parameter> parameters;
  for (int j = 0; j < n; ++j) {
    const double value = j == 0 ? 1e-8 : 2.0 * std::sin(0.7 * j + 0.3);
    parameters.push_back(Parameter{"p" + std::to_string(j), value});
  }
  return std::make_unique<ScalarResidualProblem<CoupledResiduals>>(parameters, n + 4);
}

std::string Sci(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3e", value);
  return buffer;
}

}  // namespace holzer::optim::testing
