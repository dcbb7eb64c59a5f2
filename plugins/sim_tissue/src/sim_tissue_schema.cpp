#include "sim_tissue_schema.hpp"

#include "softafford/mesh_io.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/strain.hpp"

namespace softafford::sim_tissue {

std::shared_ptr<const ParameterSchema> simTissueSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->plugin("model", PluginKind::DeformationModel)
      .required()
      .doc(
          "the world's own tissue model, e.g. {plugin: pd, mesh: {generate: rectangle, "
          "size: [0.1, 0.1], spacing: 0.005}, ...}: finer than, and with another material "
          "than, the controller's model");
  schema->choice("dynamics", kWorldDynamics, WorldDynamics::Dynamic)
      .doc(
          "dynamic: implicit steps of the model's own time step; quasi_static: `substeps` "
          "equilibrium solves per control period");
  schema->integer("substeps")
      .optional()
      .min(1)
      .doc(
          "model steps per control period; dynamic: must equal dt / (the model's time "
          "step), which it defaults to; quasi_static: default 1");
  schema->integer("max_substeps")
      .defaultValue(10000)
      .min(1)
      .doc(
          "bound on the model steps per control period (dt / the model's time step, or "
          "substeps): a larger number is a configuration error, since each control period "
          "would take that many solves; raise it to allow more");
  schema->real("damping").unit("1/s").defaultValue(0.0).min(0.0).doc(
      "mass-proportional (Rayleigh alpha) damping of the world's dynamic steps: after each "
      "step the velocities are divided by 1 + damping * h (SOFA plant: 0.1)");
  schema->real("grasp_radius")
      .unit("m")
      .defaultValue(0.0051)
      .greaterThan(0.0)
      .doc(
          "each tool holds the world nodes within this distance of its contact point; "
          "0.0051 on the 0.005 m grid gives the node under the contact and its two "
          "neighbours along the edge");
  schema->boolean("grasp_boundary_only")
      .defaultValue(true)
      .doc("grasp only nodes on the mesh boundary (a gripper pinches the edge)");
  schema->real("noise_sigma")
      .unit("m")
      .defaultValue(0.0)
      .min(0.0)
      .doc("standard deviation of the Gaussian noise on every marker coordinate");
  schema->real("dropout_probability")
      .defaultValue(0.0)
      .min(0.0)
      .lessThan(1.0)
      .doc("probability that a marker is missing from a frame (reported invalid)");
  schema->integer("latency_frames")
      .defaultValue(0)
      .min(0)
      .doc("frames between capture and delivery: frame k shows the state of frame k - L");
  schema->real("marker_rate")
      .unit("Hz")
      .optional()
      .greaterThan(0.0)
      .doc("tracker frame rate; default one frame per control period (1 / dt)");
  schema->section("index_mesh", meshSchema())
      .optional()
      .doc(
          "mesh whose node numbers the pipeline's contacts and markers use when the "
          "pipeline has no model (usually the 121-node controller mesh)");
  schema->choice("frame_strain", kStrainMeasures, StrainMeasure::AreaRatio)
      .doc("strain measure written as cell data `strain` in the world's .vtu frames");
  schema->boolean("fail_on_unconverged")
      .defaultValue(false)
      .doc(
          "stop the run (RuntimeFault) when a world step does not converge; otherwise "
          "warn once and count");
  return schema;
}

}  // namespace softafford::sim_tissue
