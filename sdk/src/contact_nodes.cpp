#include "softafford/contact_nodes.hpp"

#include <vector>

namespace softafford {

std::string ContactNodeProblem::message() const {
  const std::string what = "contact node " + std::to_string(node);
  switch (kind) {
    case Kind::OutOfRange:
      return what + " is out of range (mesh has " + std::to_string(node_count) + " nodes)";
    case Kind::Fixed:
      return what + " is a fixed node";
    case Kind::Repeated:
      break;
  }
  return what + " is listed twice";
}

std::optional<ContactNodeProblem> findContactNodeProblem(const NodeList& contacts, int node_count,
                                                         const NodeList& fixed) {
  constexpr int kFree = -1, kFixed = -2;
  std::vector<long long> owner(node_count > 0 ? node_count : 0, kFree);  // contact index, or
  for (int node : fixed)                                                 // kFree / kFixed
    if (node >= 0 && node < node_count) owner[node] = kFixed;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const int node = contacts[k];
    ContactNodeProblem problem{ContactNodeProblem::Kind::OutOfRange, k, k, node, node_count};
    if (node < 0 || node >= node_count) return problem;
    if (owner[node] == kFixed) {
      problem.kind = ContactNodeProblem::Kind::Fixed;
      return problem;
    }
    if (owner[node] >= 0) {
      problem.kind = ContactNodeProblem::Kind::Repeated;
      problem.first = static_cast<std::size_t>(owner[node]);
      return problem;
    }
    owner[node] = static_cast<long long>(k);
  }
  return std::nullopt;
}

}  // namespace softafford
