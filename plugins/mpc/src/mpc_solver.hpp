// MpcSolver: solves the linearised MPC problem of paper eqs. 6-8 (mpc_problem.hpp) with NLopt.
//
// Scaling: NLopt sees u = x / a_max (so every norm bound is ||u_i,c|| <= 1), the cost divided
// by a_max^2 times the first step's Gauss-Newton curvature (HorizonCost::curvatureScale, so
// its Hessian in u is O(1), which SLSQP's identity start of BFGS suits), and every constraint
// in units of a_max: ||u_i,c||^2 - 1 <= 0, n^T u_i,c / |n| - b / (|n| a_max) <= 0, and the
// strain rows of strain_rows.hpp. Gradients are analytic (HorizonCost).
//
// Outcomes, in order:
// - strain already outside its bounds at s_0 (infeasible start): the plan is the single action
//   a_0 minimising the worst predicted bound excess, max_e max(eps_e(a_0) - eps_max, eps_min -
//   eps_e(a_0)), under the norm and half-space bounds (variables (u_0, t), minimise t, SLSQP);
//   later actions are 0; infeasible_start = true. Never a NaN. With recover_with_cost
//   (plugin: infeasible_start: with_cost) the cost is minimised from that plan with every strain
//   bound relaxed by r = (v_0 + max(v*, 0)) / 2, v_0 the worst violation now and v* the one the
//   least-violation action reaches: the worst predicted violation after a_0 is at most halfway from
//   v_0 to v* (it shrinks every step) while the task goes on, instead of a full step away from it
//   that undoes the task's progress (the chattering of the least-violation action alone at an
//   active limit). Skipped when v* is not below v_0 (the least-violation plan is returned).
// - otherwise the cheapest feasible (within 10 * constraint_tolerance, min 1e-7, units of
//   a_max) of: NLopt's point; the best feasible point any objective evaluation saw, the zero
//   plan at worst (used_best_feasible); and, when NLopt's point is infeasible or a budget
//   (max_time, max_evaluations) stopped it, NLopt's and the last evaluated points scaled
//   toward 0 by bisection until feasible (scaled_down; 0 is feasible and every constraint
//   convex, so this always succeeds).
// Faults: std::invalid_argument for an inconsistent problem (validate()); RuntimeFault when
// the features fail (rethrown from inside the solver) or NLopt rejects its arguments.
#pragma once

#include "function_features.hpp"
#include "mpc_problem.hpp"

namespace softafford::mpc {

class MpcSolver {
 public:
  explicit MpcSolver(MpcSettings settings = {}) : settings_(settings) {}
  const MpcSettings& settings() const { return settings_; }
  MpcResult solve(const MpcProblem& problem, const FeatureFunction& features) const;

 private:
  MpcSettings settings_;
};

}  // namespace softafford::mpc
