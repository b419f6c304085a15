#include "optim/problem.hpp"

#include <cmath>
#include <exception>
#include <sstream>

namespace holzer::optim {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

bool ValidateProblem(const LeastSquaresProblem& problem, std::string* error) {
  try {
    const std::vector<Parameter>& parameters = problem.parameters();
    const int m = problem.NumResiduals();
    if (parameters.empty()) return Fail(error, "expected at least one parameter, got none");
    if (m < 1) {
      return Fail(error, "expected at least one residual, got " + std::to_string(m));
    }
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      const Parameter& p = parameters[j];
      const std::string where = "parameter " + std::to_string(j) + " '" + p.name + "': ";
      if (!std::isfinite(p.initial)) {
        return Fail(error, where + "expected a finite initial value, got " + Number(p.initial));
      }
      if (!(std::isfinite(p.scale) && p.scale > 0.0)) {
        return Fail(error, where + "expected a finite scale > 0, got " + Number(p.scale));
      }
      if (std::isnan(p.lower) || std::isnan(p.upper) || !(p.lower <= p.upper)) {
        return Fail(error, where + "expected lower <= upper, got lower = " + Number(p.lower) +
                               ", upper = " + Number(p.upper));
      }
      if (p.lower == std::numeric_limits<double>::infinity() ||
          p.upper == -std::numeric_limits<double>::infinity()) {
        return Fail(error, where + "expected bounds admitting a finite value, got lower = " +
                               Number(p.lower) + ", upper = " + Number(p.upper));
      }
    }
  } catch (const std::exception& e) {
    return Fail(error, std::string("problem description threw: ") + e.what());
  } catch (...) {
    return Fail(error, "problem description threw an unknown exception");
  }
  return true;
}

Eigen::VectorXd InitialPoint(const LeastSquaresProblem& problem) {
  const std::vector<Parameter>& parameters = problem.parameters();
  Eigen::VectorXd x(static_cast<Eigen::Index>(parameters.size()));
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const Parameter& p = parameters[j];
    x(static_cast<Eigen::Index>(j)) = std::min(std::max(p.initial, p.lower), p.upper);
  }
  return x;
}

}  // namespace holzer::optim
