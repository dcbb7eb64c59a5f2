#include "mpc_problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace softafford::mpc {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("mpc: " + message);
}

std::string sizes(Index rows, Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

}  // namespace

void validate(const MpcProblem& p, int feature_size) {
  require(p.dimension == 2 || p.dimension == 3, "dimension must be 2 or 3");
  require(p.contact_count >= 1, "at least one contact is needed");
  require(p.horizon >= 1 && p.horizon <= 10, "horizon must be 1..10 actions");
  require(p.discount > 0.0 && p.discount <= 1.0, "discount must be in (0, 1]");
  require(std::isfinite(p.max_action_norm) && p.max_action_norm > 0.0,
          "max_action_norm must be a positive number of m");
  const Index n_a = p.actionSize();
  require(p.markers.size() > 0 && p.markers.size() % p.dimension == 0 && p.markers.allFinite(),
          "markers must be d*e finite coordinates");
  require(p.marker_jacobian.rows() == p.markers.size() && p.marker_jacobian.cols() == n_a &&
              p.marker_jacobian.allFinite(),
          "marker_jacobian is " + sizes(p.marker_jacobian.rows(), p.marker_jacobian.cols()) +
              ", expected " + sizes(p.markers.size(), n_a) + " and finite");
  require(p.kappa_target.size() == feature_size && p.kappa_target.allFinite(),
          "kappa_target must have the features' " + std::to_string(feature_size) + " entries");
  require(p.weights.size() == feature_size && p.weights.allFinite() && p.weights.minCoeff() >= 0.0,
          "weights must be " + std::to_string(feature_size) + " finite values >= 0");
  for (const HalfSpace& h : p.half_spaces) {
    require(h.contact >= 0 && h.contact < p.contact_count, "half-space of an unknown contact");
    require(h.normal.size() == p.dimension && h.normal.allFinite() && h.normal.norm() > 0.0,
            "a half-space normal must be a non-zero vector of d entries");
    require(std::isfinite(h.offset) && h.offset >= 0.0,
            "a half-space offset must be finite and >= 0 (the zero action must be admissible)");
  }
  if (p.strain) {
    const LinearStrain& s = *p.strain;
    require(s.current.size() > 0 && s.current.allFinite(), "strain.current must be finite");
    require(
        s.jacobian.rows() == s.current.size() && s.jacobian.cols() == n_a && s.jacobian.allFinite(),
        "strain.jacobian is " + sizes(s.jacobian.rows(), s.jacobian.cols()) + ", expected " +
            sizes(s.current.size(), n_a) + " and finite");
    require(std::isfinite(s.min) && std::isfinite(s.max) && s.min < s.max,
            "strain bounds must be finite with min < max");
  }
  require(p.initial_guess.size() == 0 ||
              (p.initial_guess.size() == p.variableCount() && p.initial_guess.allFinite()),
          "initial_guess must be empty or h*d*l finite values");
}

Vector shiftedWarmStart(const Vector& previous, int action_size, int horizon) {
  Vector x = Vector::Zero(static_cast<Index>(action_size) * horizon);
  const Index previous_steps = action_size > 0 ? previous.size() / action_size : 0;
  if (previous_steps == 0) return x;
  for (int i = 0; i < horizon; ++i) {
    const Index source = std::min<Index>(i + 1, previous_steps - 1);
    x.segment(static_cast<Index>(i) * action_size, action_size) =
        previous.segment(source * action_size, action_size);
  }
  return x;
}

nlopt_algorithm algorithmFromName(const std::string& name) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0)
    throw std::invalid_argument("mpc: NLopt has no algorithm '" + name + "'");
  switch (a) {
    case NLOPT_LD_SLSQP:
    case NLOPT_LD_MMA:
    case NLOPT_LD_CCSAQ:
    case NLOPT_LN_COBYLA:
      return a;
    default:
      throw std::invalid_argument("mpc: NLopt algorithm '" + name +
                                  "' does not take inequality constraints (use LD_SLSQP, "
                                  "LD_MMA, LD_CCSAQ or LN_COBYLA)");
  }
}

}  // namespace softafford::mpc
