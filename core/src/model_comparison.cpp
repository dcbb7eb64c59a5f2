#include "model_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "softafford/config_error.hpp"

namespace softafford::core {

namespace {

void checkCompatible(const DeformationModel& model, const DeformationModel& reference) {
  const Mesh& a = model.mesh();
  const Mesh& b = reference.mesh();
  if (a.dimension != b.dimension || a.nodeCount() != b.nodeCount())
    throw std::invalid_argument(
        "model comparison: the models have different meshes (" + std::to_string(a.nodeCount()) +
        " nodes in " + std::to_string(a.dimension) + "D vs " + std::to_string(b.nodeCount()) +
        " nodes in " + std::to_string(b.dimension) + "D)");
  const double extent = std::max(b.rest.cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::Index worst = [&] {
    Eigen::Index index = 0;
    (a.rest - b.rest).cwiseAbs().maxCoeff(&index);
    return index;
  }();
  if (std::abs(a.rest(worst) - b.rest(worst)) > 1e-9 * extent)
    throw std::invalid_argument("model comparison: the rest positions differ (node " +
                                std::to_string(worst / a.dimension) + ")");
  NodeList fa = model.fixedNodes(), fb = reference.fixedNodes();
  std::sort(fa.begin(), fa.end());
  std::sort(fb.begin(), fb.end());
  if (fa != fb)
    throw std::invalid_argument("model comparison: the models fix different nodes (" +
                                std::to_string(fa.size()) + " vs " + std::to_string(fb.size()) +
                                " fixed nodes)");
}

}  // namespace

ModelComparison compareStaticResponse(DeformationModel& model, DeformationModel& reference,
                                      const NodeList& contacts, const Vector& action) {
  checkCompatible(model, reference);
  const int d = reference.dimension();
  const int n = reference.nodeCount();
  if (action.size() != d * static_cast<Index>(contacts.size()))
    throw std::invalid_argument("model comparison: the action needs " +
                                std::to_string(d * contacts.size()) + " entries, got " +
                                std::to_string(action.size()));
  ModelComparison c;
  c.nodes = n;
  c.dimension = d;
  c.contacts = contacts;
  c.action = action;
  for (DeformationModel* m : {&model, &reference}) {
    m->reset();
    m->setContacts(contacts);
  }
  c.model_report = model.solveStatic(action);
  c.reference_report = reference.solveStatic(action);

  c.fixed.assign(n, 0);
  for (int node : reference.fixedNodes()) c.fixed[node] = 1;
  const Vector u_model = model.positions() - model.mesh().rest;
  const Vector u_reference = reference.positions() - reference.mesh().rest;
  c.displacement_model.resize(n);
  c.displacement_reference.resize(n);
  c.error.resize(n);
  double sum_reference = 0.0, sum_error = 0.0;
  int moving = 0;
  for (int i = 0; i < n; ++i) {
    c.displacement_model(i) = u_model.segment(d * i, d).norm();
    c.displacement_reference(i) = u_reference.segment(d * i, d).norm();
    c.error(i) = (u_model - u_reference).segment(d * i, d).norm();
    if (c.fixed[i]) continue;
    ++moving;
    sum_reference += c.displacement_reference(i) * c.displacement_reference(i);
    sum_error += c.error(i) * c.error(i);
  }
  if (moving == 0 || !(sum_reference > 0.0))
    throw std::invalid_argument(
        "model comparison: the reference model does not move (zero action or every node "
        "fixed); nothing to normalise the error by");
  c.normaliser = sum_reference / moving;
  c.nmse = c.error.array().square() / c.normaliser;
  c.nmse_mean = sum_error / sum_reference;
  c.nmse_max = c.nmse.maxCoeff(&c.nmse_max_node);
  c.relative_l2 = std::sqrt(c.nmse_mean);
  c.max_displacement_model = c.displacement_model.maxCoeff();
  c.max_displacement_reference = c.displacement_reference.maxCoeff();
  return c;
}

void writeNmseCsv(const ModelComparison& c, const Mesh& mesh, const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) throw RuntimeFault("cannot write '" + path + "'");
  std::vector<char> contact(c.nodes, 0);
  for (int node : c.contacts) contact[node] = 1;
  std::fprintf(file, "node,x,y,z,fixed,contact,u_model,u_reference,error,nmse\n");
  const int d = mesh.dimension;
  for (int i = 0; i < c.nodes; ++i) {
    const double z = d == 3 ? mesh.rest(3 * i + 2) : 0.0;
    std::fprintf(file, "%d,%.9g,%.9g,%.9g,%d,%d,%.9g,%.9g,%.9g,%.9g\n", i, mesh.rest(d * i),
                 mesh.rest(d * i + 1), z, c.fixed[i], contact[i], c.displacement_model(i),
                 c.displacement_reference(i), c.error(i), c.nmse(i));
  }
  const bool failed = std::ferror(file) != 0;
  if (std::fclose(file) != 0 || failed) throw RuntimeFault("error writing '" + path + "'");
}

}  // namespace softafford::core
