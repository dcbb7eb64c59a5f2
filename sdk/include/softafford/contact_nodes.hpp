// The one check of a model's contact nodes, shared by the core (at the pipeline's
// `contacts:` entries) and by every DeformationModel::setContacts.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "softafford/types.hpp"

namespace softafford {

/// The first problem of a contact list, in list order.
struct ContactNodeProblem {
  enum class Kind {
    OutOfRange,  ///< not a node of the mesh
    Fixed,       ///< a fixed (Dirichlet) node of the model
    Repeated,    ///< the node of an earlier contact
  };
  Kind kind;
  std::size_t index;  ///< position of the offending contact in the list
  std::size_t first;  ///< Repeated: position of the earlier contact with the same node
  int node;           ///< the offending node
  int node_count;     ///< nodes of the mesh

  /// "contact node 12 is listed twice", "contact node 5 is a fixed node", "contact node 99 is
  /// out of range (mesh has 80 nodes)".
  std::string message() const;
};

/// Checks `contacts` (node indices) against a mesh of `node_count` nodes with `fixed` nodes
/// (any order): each in range, none fixed, none twice. For every contact the checks run in
/// that order; the first failing contact is returned, std::nullopt when all pass.
std::optional<ContactNodeProblem> findContactNodeProblem(const NodeList& contacts, int node_count,
                                                         const NodeList& fixed);

}  // namespace softafford
