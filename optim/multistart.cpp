#include "optim/multistart.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace holzer::optim {

namespace {

/// The problem with its initial point replaced (everything else forwarded).
class StartedAt : public LeastSquaresProblem {
 public:
  StartedAt(const LeastSquaresProblem& problem, const Eigen::VectorXd& start)
      : problem_(problem), parameters_(problem.parameters()) {
    for (size_t j = 0; j < parameters_.size(); ++j) parameters_[j].initial = start(j);
  }
  const std::vector<Parameter>& parameters() const override { return parameters_; }
  int NumResiduals() const override { return problem_.NumResiduals(); }
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string* error) const override {
    return problem_.Residuals(x, r, error);
  }
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* error) const override {
    return problem_.Jacobian(x, r, J, error);
  }

 private:
  const LeastSquaresProblem& problem_;
  std::vector<Parameter> parameters_;
};

}  // namespace

std::vector<Eigen::VectorXd> LatinHypercubeStarts(const LeastSquaresProblem& problem, int starts,
                                                  unsigned seed) {
  if (starts < 1) throw std::invalid_argument("multistart: expected starts >= 1");
  const std::vector<Parameter>& p = problem.parameters();
  for (const Parameter& q : p)
    if (!std::isfinite(q.lower) || !std::isfinite(q.upper))
      throw std::invalid_argument("multistart: parameter '" + q.name +
                                  "' needs finite bounds to spread starts over");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> out(starts, Eigen::VectorXd(p.size()));
  std::vector<int> strata(starts);
  for (size_t j = 0; j < p.size(); ++j) {
    std::iota(strata.begin(), strata.end(), 0);
    std::shuffle(strata.begin(), strata.end(), rng);
    for (int s = 0; s < starts; ++s)
      out[s](j) = p[j].lower + (strata[s] + unit(rng)) / starts * (p[j].upper - p[j].lower);
  }
  return out;
}

MultistartResult SolveMultistart(const LeastSquaresProblem& problem,
                                 const MultistartOptions& options) {
  MultistartResult result;
  if (options.include_initial) result.starts.push_back(InitialPoint(problem));
  for (const Eigen::VectorXd& x : LatinHypercubeStarts(problem, options.starts, options.seed))
    result.starts.push_back(x);
  int best = -1;
  for (const Eigen::VectorXd& start : result.starts) {
    result.solves.push_back(SolveLevenbergMarquardt(StartedAt(problem, start), options.local));
    const Estimate& e = result.solves.back();
    if (e.x.size() == 0 || !std::isfinite(e.report.final_cost)) continue;
    if (best < 0 || e.report.final_cost < result.solves[best].report.final_cost)
      best = static_cast<int>(result.solves.size()) - 1;
  }
  result.best = result.solves[std::max(best, 0)];
  if (best < 0) return result;
  const double c = result.best.report.final_cost;
  for (const Estimate& e : result.solves)
    if (e.x.size() > 0 && std::abs(e.report.final_cost - c) <=
                              options.same_cost_tolerance * std::max(std::abs(c), 1.0))
      ++result.reached_best;
  return result;
}

}  // namespace holzer::optim
