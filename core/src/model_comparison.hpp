// Comparing two deformation models on the same mesh and boundary (paper Fig. 6a, "PD vs
// SOFA"; here PD vs the fem plugin): both are reset, given the same contact nodes, driven by
// the same contact displacement to quasi-static equilibrium (solveStatic), and their nodal
// displacements compared node by node.
//
// Per-node normalised squared error, with u_i = q_i - X_i the displacement (m) of node i:
//   nmse_i = |u_model,i - u_reference,i|^2 / ubar^2,
//   ubar^2 = (1/m) sum_{j not fixed} |u_reference,j|^2   (mean squared reference displacement
//                                                          over the m nodes that are not fixed).
// So nmse_mean (the mean of nmse_i over the non-fixed nodes) equals
//   sum_i |u_model,i - u_reference,i|^2 / sum_i |u_reference,i|^2,
// the usual NMSE of the whole displacement field; fixed nodes have nmse 0 in both models and
// are excluded from the mean (they are the orange reference circles of Fig. 6a).
#pragma once

#include <string>
#include <vector>

#include "softafford/deformation_model.hpp"

namespace softafford::core {

struct ModelComparison {
  int nodes = 0;
  int dimension = 0;
  NodeList contacts;
  Vector action;                  ///< d*l, m
  std::vector<char> fixed;        ///< per node: 1 if fixed (in both models)
  Vector displacement_model;      ///< per node |u_model,i|, m
  Vector displacement_reference;  ///< per node |u_reference,i|, m
  Vector error;                   ///< per node |u_model,i - u_reference,i|, m
  Vector nmse;                    ///< per node, dimensionless (see above)
  double normaliser = 0.0;        ///< ubar^2, m^2
  double nmse_mean = 0.0;         ///< mean over non-fixed nodes
  double nmse_max = 0.0;
  int nmse_max_node = -1;
  double relative_l2 = 0.0;  ///< |U_model - U_reference| / |U_reference| = sqrt(nmse_mean)
  double max_displacement_model = 0.0;      ///< m
  double max_displacement_reference = 0.0;  ///< m
  SolveReport model_report, reference_report;
  bool converged() const { return model_report.converged && reference_report.converged; }
};

/// Runs the comparison. Both models must have the same dimension, node count, rest positions
/// (within 1e-9 of the mesh extent) and fixed nodes; throws std::invalid_argument naming the
/// difference otherwise, or if the reference does not move at all (nothing to normalise by).
/// Contact errors propagate (ConfigError from setContacts). Unconverged solves do not throw:
/// they are reported in model_report / reference_report (check converged()). Both models are
/// left in their solved states with `contacts` set.
ModelComparison compareStaticResponse(DeformationModel& model, DeformationModel& reference,
                                      const NodeList& contacts, const Vector& action);

/// Writes one row per node: node, x, y, z (rest, m; z = 0 in 2D), fixed, contact,
/// u_model, u_reference, error (m), nmse. Throws RuntimeFault if the file cannot be written.
void writeNmseCsv(const ModelComparison& comparison, const Mesh& mesh, const std::string& path);

}  // namespace softafford::core
