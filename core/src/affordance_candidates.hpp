// Candidate contacts for the affordance ranking (paper Sec. III-C, eq. 18; setup.md
// "Candidate contacts for affordance"): the `affordance.candidates` groups of a pipeline,
// each an explicit node list or a sample of the model's boundary, with one action set
// (ActionSet: ball, outward half-ball, or outward half-ball with a smaller inward ball).
//
//   affordance:
//     candidates:
//       - nodes: [11, 22, 33]                 # explicit model nodes
//         action_set: half_ball              # ball (default) | half_ball
//         outward: [-1.0, 0.0]                # outward normal (default: the mesh boundary's)
//         inward_radius: 5.0e-5               # m, optional smaller inward ball
//       - boundary: {every: 2}                # every 2nd free boundary node, index order
//       - boundary: {spacing: 0.02}           # greedy: nodes >= 0.02 m from every one taken
#pragma once

#include <memory>
#include <vector>

#include "softafford/action_set.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

struct Candidate {
  int node = -1;                 ///< model node
  Vector position;               ///< rest position (d), m
  ActionSet action_set;          ///< in the world frame, m
  const Value* entry = nullptr;  ///< the candidates group it came from (for errors)
};

/// The schema of one `affordance.candidates` entry.
std::shared_ptr<const ParameterSchema> candidateGroupSchema();

/// The boundary nodes of the mesh (2D triangles: nodes on edges of one triangle; tetrahedra:
/// nodes on faces of one tet), ascending, and their outward unit normals (the normalised sum
/// of the adjacent boundary edges' or faces' outward normals). Throws RuntimeFault for a 3D
/// surface mesh (no inside).
struct MeshBoundary {
  std::vector<int> nodes;
  std::vector<Vector> normals;  ///< one per node
};
MeshBoundary meshBoundary(const Mesh& mesh);

/// The candidates of every group in `groups` (the validated `affordance.candidates` list), in
/// group order, each node once (a node listed twice, fixed or out of range is a ConfigError
/// at its entry). `radius` (m) is the outward radius of every action set.
std::vector<Candidate> resolveCandidates(const DeformationModel& model, const Value& groups,
                                         double radius);

}  // namespace softafford::core
