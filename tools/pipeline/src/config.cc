#include "foresight/pipeline/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "foresight/common/check.h"
#include "foresight/common/atomic_file.h"
#include "yaml_reader.h"

namespace foresight {

using internal::YamlReader;

void SnapshotConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".top_down_width_px", top_down_width_px, 64, 8192);
}

void SscConfig::validate(const std::string& prefix) const {
  network.validate(prefix);
  requireInRange(prefix + ".rate_hz", rate_hz, 0.001, 1000.0);
  predictor.validate(prefix);
}

void EpisodeConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".duration_s", duration_s, 0.1, 1e6);
  requireInRange(prefix + ".eval_period_s", eval_period_s, 0.1, 1e6);
}

void ForesightConfig::validate() const {
  scene.generator.validate("scene");
  ground_truth.validate("ground_truth");
  camera.validate("camera");
  simulator.validate("simulator");
  mapping.mapConfig(ground_truth.voxel_size_m).validate("mapping");
  mapping.integrator.validate("mapping.integrator");
  ssc.validate("ssc");
  fusion.validate("fusion");
  const Approach& a = approachByName(approach, "approach");
  effectivePlanner().validate("planner");
  episode.validate("episode");
  if ((a.usesPrediction() || planner.gain.set == GainSet::kSsc) && !ssc.network.enabled()) {
    throwInvalid("ssc.model", "approach '" + approach + "' with gain set '" +
                                  gainSetName(planner.gain.set) +
                                  "' needs a scene-completion model; allowed: " +
                                  sceneCompletionModelNames());
  }
  snapshot.validate("snapshot");
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// Camera mount as position + roll/pitch/yaw of the camera's viewing direction in the body frame
// (all zero: looking along body x), composed with the optical-axis convention.
Transform mountFrom(const std::vector<double>& position, const std::vector<double>& rpy_deg) {
  Transform T = defaultCameraMount();
  const Mat3d R_B_view = (Eigen::AngleAxisd(rpy_deg[2] * kDeg, Vec3d::UnitZ()) *
                          Eigen::AngleAxisd(rpy_deg[1] * kDeg, Vec3d::UnitY()) *
                          Eigen::AngleAxisd(rpy_deg[0] * kDeg, Vec3d::UnitX()))
                             .toRotationMatrix();
  T.linear() = R_B_view * defaultCameraMount().linear();
  T.translation() = Vec3d(position[0], position[1], position[2]);
  return T;
}

std::vector<double> mountRpyDeg(const Transform& T_B_C) {
  const Mat3d R = T_B_C.linear() * defaultCameraMount().linear().transpose();
  const Vec3d ypr = R.eulerAngles(2, 1, 0);
  return {ypr[2] / kDeg, ypr[1] / kDeg, ypr[0] / kDeg};
}

void readGenerator(YamlReader r, SceneSourceConfig* s) {
  r.read("file", &s->file);
  r.read("seed", &s->seed);
  std::string preset(housePresetName(s->generator.preset));
  r.read("preset", &preset);
  const auto p = parseHousePreset(preset);
  if (!p) r.fail("preset", "got '" + preset + "', allowed: apartment, house, office");
  HouseGeneratorConfig& g = s->generator;
  g.preset = *p;
  r.read("size_scale", &g.size_scale);
  r.read("min_ceiling_height_m", &g.min_ceiling_height_m);
  r.read("max_ceiling_height_m", &g.max_ceiling_height_m);
  r.read("exterior_wall_thickness_m", &g.exterior_wall_thickness_m);
  r.read("interior_wall_thickness_m", &g.interior_wall_thickness_m);
  r.read("door_width_m", &g.door_width_m);
  r.read("door_height_m", &g.door_height_m);
  r.read("furniture_density", &g.furniture_density);
  r.read("small_objects_per_surface", &g.small_objects_per_surface);
  r.read("start_clearance_m", &g.start_clearance_m);
  r.read("min_start_height_m", &g.min_start_height_m);
  r.read("max_start_height_m", &g.max_start_height_m);
  r.finish();
}

void readCamera(YamlReader r, RgbdCameraConfig* c) {
  int width = c->intrinsics.width, height = c->intrinsics.height;
  double hfov_deg = 2.0 * std::atan(0.5 * width / c->intrinsics.fx) / kDeg;
  r.read("width", &width);
  r.read("height", &height);
  r.read("hfov_deg", &hfov_deg);
  requireInRange(r.file() + ": " + r.field("hfov_deg"), hfov_deg, 10.0, 170.0);
  requireInRange(r.file() + ": " + r.field("width"), width, 8, 8192);
  requireInRange(r.file() + ": " + r.field("height"), height, 8, 8192);
  c->intrinsics = CameraIntrinsics::fromHorizontalFov(width, height, hfov_deg * kDeg);
  r.read("rate_hz", &c->rate_hz);
  r.read("max_depth_m", &c->max_depth_m);
  r.read("num_threads", &c->num_threads);
  std::vector<double> position{c->T_B_C.translation().x(), c->T_B_C.translation().y(),
                               c->T_B_C.translation().z()};
  std::vector<double> rpy = mountRpyDeg(c->T_B_C);
  r.read("mount_position_m", &position, 3);
  r.read("mount_rpy_deg", &rpy, 3);
  c->T_B_C = mountFrom(position, rpy);
  YamlReader n = r.child("noise");
  n.read("enabled", &c->noise.enabled);
  n.read("sigma_a_m", &c->noise.sigma_a_m);
  n.read("sigma_b_per_m", &c->noise.sigma_b_per_m);
  n.read("sigma_z0_m", &c->noise.sigma_z0_m);
  n.read("dropout_start_deg", &c->noise.dropout_start_deg);
  n.read("dropout_full_deg", &c->noise.dropout_full_deg);
  n.finish();
  r.finish();
}

void readVec3(YamlReader& r, const std::string& key, Vec3d* v) {
  std::vector<double> x{v->x(), v->y(), v->z()};
  r.read(key, &x, 3);
  *v = Vec3d(x[0], x[1], x[2]);
}

void readSimulator(YamlReader r, SimulatorConfig* s) {
  r.read("physics_dt_s", &s->physics_dt_s);
  std::string policy = s->collision_policy == CollisionPolicy::kStop ? "stop" : "continue";
  r.read("collision_policy", &policy);
  if (policy == "stop") {
    s->collision_policy = CollisionPolicy::kStop;
  } else if (policy == "continue") {
    s->collision_policy = CollisionPolicy::kContinue;
  } else {
    r.fail("collision_policy", "got '" + policy + "', allowed: stop, continue");
  }
  r.read("collision_debounce_s", &s->collision_debounce_s);
  YamlReader v = r.child("vehicle");
  QuadrotorConfig& q = s->vehicle;
  v.read("mass_kg", &q.mass_kg);
  readVec3(v, "inertia_kgm2", &q.inertia_kgm2);
  v.read("arm_length_m", &q.arm_length_m);
  v.read("thrust_coefficient", &q.thrust_coefficient);
  v.read("torque_coefficient", &q.torque_coefficient);
  v.read("max_rotor_speed_rad_s", &q.max_rotor_speed_rad_s);
  v.read("min_rotor_speed_rad_s", &q.min_rotor_speed_rad_s);
  v.read("motor_time_constant_up_s", &q.motor_time_constant_up_s);
  v.read("motor_time_constant_down_s", &q.motor_time_constant_down_s);
  v.read("rotor_drag_coefficient", &q.rotor_drag_coefficient);
  v.read("collision_radius_m", &q.collision_radius_m);
  v.finish();
  YamlReader c = r.child("controller");
  Se3ControllerConfig& k = s->controller;
  readVec3(c, "position_gain", &k.position_gain);
  readVec3(c, "velocity_gain", &k.velocity_gain);
  readVec3(c, "attitude_gain", &k.attitude_gain);
  readVec3(c, "angular_rate_gain", &k.angular_rate_gain);
  c.read("max_position_error_m", &k.max_position_error_m);
  c.read("max_tilt_deg", &k.max_tilt_deg);
  c.read("min_vertical_accel_g", &k.min_vertical_accel_g);
  c.read("max_desired_rate_rad_s", &k.max_desired_rate_rad_s);
  c.read("drag_feedforward", &k.drag_feedforward);
  c.finish();
  r.finish();
}

void readMapping(YamlReader r, MappingConfig* m) {
  r.read("truncation_m", &m->truncation_m);
  r.read("min_weight", &m->min_weight);
  r.read("occupied_distance_m", &m->occupied_distance_m);
  YamlReader i = r.child("integrator");
  TsdfIntegratorConfig& c = m->integrator;
  i.read("min_range_m", &c.min_range_m);
  i.read("max_range_m", &c.max_range_m);
  i.read("carve_beyond_max_range", &c.carve_beyond_max_range);
  std::string weighting = c.weighting == TsdfWeighting::kConstant ? "constant" : "inverse_square";
  i.read("weighting", &weighting);
  if (weighting == "constant") {
    c.weighting = TsdfWeighting::kConstant;
  } else if (weighting == "inverse_square") {
    c.weighting = TsdfWeighting::kInverseSquare;
  } else {
    i.fail("weighting", "got '" + weighting + "', allowed: constant, inverse_square");
  }
  i.read("weight_dropoff", &c.weight_dropoff);
  i.read("dropoff_epsilon_m", &c.dropoff_epsilon_m);
  i.read("max_weight", &c.max_weight);
  i.read("normal_projection", &c.normal_projection);
  i.read("surface_point_updates", &c.surface_point_updates);
  i.read("num_threads", &c.num_threads);
  i.finish();
  r.finish();
}

void emitMapping(YAML::Emitter& out, const MappingConfig& m) {
  out << YAML::Key << "mapping" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "truncation_m" << YAML::Value << m.truncation_m;
  out << YAML::Key << "min_weight" << YAML::Value << m.min_weight;
  out << YAML::Key << "occupied_distance_m" << YAML::Value << m.occupied_distance_m;
  const TsdfIntegratorConfig& c = m.integrator;
  out << YAML::Key << "integrator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min_range_m" << YAML::Value << c.min_range_m;
  out << YAML::Key << "max_range_m" << YAML::Value << c.max_range_m;
  out << YAML::Key << "carve_beyond_max_range" << YAML::Value << c.carve_beyond_max_range;
  out << YAML::Key << "weighting" << YAML::Value
      << (c.weighting == TsdfWeighting::kConstant ? "constant" : "inverse_square");
  out << YAML::Key << "weight_dropoff" << YAML::Value << c.weight_dropoff;
  out << YAML::Key << "dropoff_epsilon_m" << YAML::Value << c.dropoff_epsilon_m;
  out << YAML::Key << "max_weight" << YAML::Value << c.max_weight;
  out << YAML::Key << "normal_projection" << YAML::Value << c.normal_projection;
  out << YAML::Key << "surface_point_updates" << YAML::Value << c.surface_point_updates;
  out << YAML::Key << "num_threads" << YAML::Value << c.num_threads;
  out << YAML::EndMap << YAML::EndMap;
}

void readSsc(YamlReader r, SscConfig* s) {
  r.read("model", &s->network.model);
  r.read("weights", &s->network.weights);
  r.read("num_threads", &s->network.num_threads);
  r.read("rate_hz", &s->rate_hz);
  SscPredictorConfig& p = s->predictor;
  r.read("view_min_range_m", &p.view_min_range_m);
  r.read("view_max_range_m", &p.view_max_range_m);
  YamlReader pl = r.child("placement");
  pl.read("forward_offset_m", &p.placement.forward_offset_m);
  pl.read("lateral_offset_m", &p.placement.lateral_offset_m);
  pl.read("floor_voxels_below", &p.placement.floor_voxels_below);
  pl.finish();
  YamlReader e = r.child("encoder");
  e.read("margin_m", &p.encoder.margin_m);
  e.read("min_depth_m", &p.encoder.min_depth_m);
  e.read("max_depth_m", &p.encoder.max_depth_m);
  e.read("sample_offset", &p.encoder.sample_offset);
  e.read("num_threads", &p.encoder.num_threads);
  e.finish();
  YamlReader g = r.child("grid_encoder");
  g.read("truncation_m", &p.grid_encoder.truncation_m);
  g.read("min_depth_m", &p.grid_encoder.min_depth_m);
  g.read("max_depth_m", &p.grid_encoder.max_depth_m);
  g.read("num_threads", &p.grid_encoder.num_threads);
  g.finish();
  r.finish();
}

void readFusion(YamlReader r, FusionConfig* f) {
  std::string strategy = fusionStrategyName(f->strategy);
  r.read("strategy", &strategy);
  f->strategy = parseFusionStrategy(strategy, r.file() + ": " + r.field("strategy"));
  r.read("p_occupied_const", &f->p_occupied_const);
  r.read("p_free_const", &f->p_free_const);
  r.read("p_scfusion", &f->p_scfusion);
  r.read("clamp_min_probability", &f->clamp_min_probability);
  r.read("clamp_max_probability", &f->clamp_max_probability);
  r.read("decay_distance_m", &f->decay_distance_m);
  r.read("confidence_threshold", &f->confidence_threshold);
  r.finish();
}

void emitFusion(YAML::Emitter& out, const FusionConfig& f) {
  out << YAML::Key << "fusion" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "strategy" << YAML::Value << fusionStrategyName(f.strategy);
  out << YAML::Key << "p_occupied_const" << YAML::Value << f.p_occupied_const;
  out << YAML::Key << "p_free_const" << YAML::Value << f.p_free_const;
  out << YAML::Key << "p_scfusion" << YAML::Value << f.p_scfusion;
  out << YAML::Key << "clamp_min_probability" << YAML::Value << f.clamp_min_probability;
  out << YAML::Key << "clamp_max_probability" << YAML::Value << f.clamp_max_probability;
  out << YAML::Key << "decay_distance_m" << YAML::Value << f.decay_distance_m;
  out << YAML::Key << "confidence_threshold" << YAML::Value << f.confidence_threshold;
  out << YAML::EndMap;
}

void readPlanner(YamlReader r, PlannerConfig* p) {
  r.read("expansions_per_decision", &p->expansions_per_decision);
  r.read("max_extension_m", &p->max_extension_m);
  r.read("min_extension_m", &p->min_extension_m);
  r.read("density_radius_m", &p->density_radius_m);
  r.read("near_radius_m", &p->near_radius_m);
  r.read("crop_margin_m", &p->crop_margin_m);
  r.read("yaw_samples", &p->yaw_samples);
  r.read("min_height_m", &p->min_height_m);
  r.read("max_height_m", &p->max_height_m);
  r.read("min_value", &p->min_value);
  r.read("max_tree_nodes", &p->max_tree_nodes);
  r.read("safety_margin_m", &p->traversability.safety_margin_m);
  r.read("clearing_radius_m", &p->traversability.clearing_radius_m);
  YamlReader l = r.child("limits");
  l.read("max_speed_m_s", &p->limits.max_speed_m_s);
  l.read("max_acceleration_m_s2", &p->limits.max_acceleration_m_s2);
  l.read("max_yaw_rate_rad_s", &p->limits.max_yaw_rate_rad_s);
  l.read("min_duration_s", &p->limits.min_duration_s);
  l.finish();
  YamlReader g = r.child("gain");
  std::string set = gainSetName(p->gain.set);
  g.read("set", &set);
  p->gain.set = parseGainSet(set, g.file() + ": " + g.field("set"));
  g.read("alpha", &p->gain.alpha);
  g.read("beta", &p->gain.beta);
  g.read("gamma", &p->gain.gamma);
  g.read("logit_max", &p->gain.logit_max);
  g.read("max_range_m", &p->gain.max_range_m);
  g.read("azimuth_step_deg", &p->gain.azimuth_step_deg);
  g.read("elevation_rays", &p->gain.elevation_rays);
  g.finish();
  r.finish();
}

void emitPlanner(YAML::Emitter& out, const PlannerConfig& p) {
  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "expansions_per_decision" << YAML::Value << p.expansions_per_decision;
  out << YAML::Key << "max_extension_m" << YAML::Value << p.max_extension_m;
  out << YAML::Key << "min_extension_m" << YAML::Value << p.min_extension_m;
  out << YAML::Key << "density_radius_m" << YAML::Value << p.density_radius_m;
  out << YAML::Key << "near_radius_m" << YAML::Value << p.near_radius_m;
  out << YAML::Key << "crop_margin_m" << YAML::Value << p.crop_margin_m;
  out << YAML::Key << "yaw_samples" << YAML::Value << p.yaw_samples;
  out << YAML::Key << "min_height_m" << YAML::Value << p.min_height_m;
  out << YAML::Key << "max_height_m" << YAML::Value << p.max_height_m;
  out << YAML::Key << "min_value" << YAML::Value << p.min_value;
  out << YAML::Key << "max_tree_nodes" << YAML::Value << p.max_tree_nodes;
  out << YAML::Key << "safety_margin_m" << YAML::Value << p.traversability.safety_margin_m;
  out << YAML::Key << "clearing_radius_m" << YAML::Value << p.traversability.clearing_radius_m;
  out << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_speed_m_s" << YAML::Value << p.limits.max_speed_m_s;
  out << YAML::Key << "max_acceleration_m_s2" << YAML::Value << p.limits.max_acceleration_m_s2;
  out << YAML::Key << "max_yaw_rate_rad_s" << YAML::Value << p.limits.max_yaw_rate_rad_s;
  out << YAML::Key << "min_duration_s" << YAML::Value << p.limits.min_duration_s;
  out << YAML::EndMap;
  out << YAML::Key << "gain" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "set" << YAML::Value << gainSetName(p.gain.set);
  out << YAML::Key << "alpha" << YAML::Value << p.gain.alpha;
  out << YAML::Key << "beta" << YAML::Value << p.gain.beta;
  out << YAML::Key << "gamma" << YAML::Value << p.gain.gamma;
  out << YAML::Key << "logit_max" << YAML::Value << p.gain.logit_max;
  out << YAML::Key << "max_range_m" << YAML::Value << p.gain.max_range_m;
  out << YAML::Key << "azimuth_step_deg" << YAML::Value << p.gain.azimuth_step_deg;
  out << YAML::Key << "elevation_rays" << YAML::Value << p.gain.elevation_rays;
  out << YAML::EndMap << YAML::EndMap;
}

void emitSsc(YAML::Emitter& out, const SscConfig& s) {
  const SscPredictorConfig& p = s.predictor;
  out << YAML::Key << "ssc" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << s.network.model;
  out << YAML::Key << "weights" << YAML::Value << s.network.weights;
  out << YAML::Key << "num_threads" << YAML::Value << s.network.num_threads;
  out << YAML::Key << "rate_hz" << YAML::Value << s.rate_hz;
  out << YAML::Key << "view_min_range_m" << YAML::Value << p.view_min_range_m;
  out << YAML::Key << "view_max_range_m" << YAML::Value << p.view_max_range_m;
  out << YAML::Key << "placement" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "forward_offset_m" << YAML::Value << p.placement.forward_offset_m;
  out << YAML::Key << "lateral_offset_m" << YAML::Value << p.placement.lateral_offset_m;
  out << YAML::Key << "floor_voxels_below" << YAML::Value << p.placement.floor_voxels_below;
  out << YAML::EndMap;
  out << YAML::Key << "encoder" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "margin_m" << YAML::Value << p.encoder.margin_m;
  out << YAML::Key << "min_depth_m" << YAML::Value << p.encoder.min_depth_m;
  out << YAML::Key << "max_depth_m" << YAML::Value << p.encoder.max_depth_m;
  out << YAML::Key << "sample_offset" << YAML::Value << p.encoder.sample_offset;
  out << YAML::Key << "num_threads" << YAML::Value << p.encoder.num_threads;
  out << YAML::EndMap;
  out << YAML::Key << "grid_encoder" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "truncation_m" << YAML::Value << p.grid_encoder.truncation_m;
  out << YAML::Key << "min_depth_m" << YAML::Value << p.grid_encoder.min_depth_m;
  out << YAML::Key << "max_depth_m" << YAML::Value << p.grid_encoder.max_depth_m;
  out << YAML::Key << "num_threads" << YAML::Value << p.grid_encoder.num_threads;
  out << YAML::EndMap << YAML::EndMap;
}

void emitVec3(YAML::Emitter& out, const std::string& key, const Vec3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << std::vector<double>{v.x(), v.y(), v.z()};
}

void emitSimulator(YAML::Emitter& out, const SimulatorConfig& s) {
  out << YAML::Key << "simulator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "physics_dt_s" << YAML::Value << s.physics_dt_s;
  out << YAML::Key << "collision_policy" << YAML::Value
      << (s.collision_policy == CollisionPolicy::kStop ? "stop" : "continue");
  out << YAML::Key << "collision_debounce_s" << YAML::Value << s.collision_debounce_s;
  const QuadrotorConfig& q = s.vehicle;
  out << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mass_kg" << YAML::Value << q.mass_kg;
  emitVec3(out, "inertia_kgm2", q.inertia_kgm2);
  out << YAML::Key << "arm_length_m" << YAML::Value << q.arm_length_m;
  out << YAML::Key << "thrust_coefficient" << YAML::Value << q.thrust_coefficient;
  out << YAML::Key << "torque_coefficient" << YAML::Value << q.torque_coefficient;
  out << YAML::Key << "max_rotor_speed_rad_s" << YAML::Value << q.max_rotor_speed_rad_s;
  out << YAML::Key << "min_rotor_speed_rad_s" << YAML::Value << q.min_rotor_speed_rad_s;
  out << YAML::Key << "motor_time_constant_up_s" << YAML::Value << q.motor_time_constant_up_s;
  out << YAML::Key << "motor_time_constant_down_s" << YAML::Value << q.motor_time_constant_down_s;
  out << YAML::Key << "rotor_drag_coefficient" << YAML::Value << q.rotor_drag_coefficient;
  out << YAML::Key << "collision_radius_m" << YAML::Value << q.collision_radius_m;
  out << YAML::EndMap;
  const Se3ControllerConfig& k = s.controller;
  out << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  emitVec3(out, "position_gain", k.position_gain);
  emitVec3(out, "velocity_gain", k.velocity_gain);
  emitVec3(out, "attitude_gain", k.attitude_gain);
  emitVec3(out, "angular_rate_gain", k.angular_rate_gain);
  out << YAML::Key << "max_position_error_m" << YAML::Value << k.max_position_error_m;
  out << YAML::Key << "max_tilt_deg" << YAML::Value << k.max_tilt_deg;
  out << YAML::Key << "min_vertical_accel_g" << YAML::Value << k.min_vertical_accel_g;
  out << YAML::Key << "max_desired_rate_rad_s" << YAML::Value << k.max_desired_rate_rad_s;
  out << YAML::Key << "drag_feedforward" << YAML::Value << k.drag_feedforward;
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace

ForesightConfig parseConfig(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = internal::parseYaml(yaml_text, source);
  ForesightConfig c;
  YamlReader r(root, source, "");
  r.read("seed", &c.seed);
  readGenerator(r.child("scene"), &c.scene);
  YamlReader gt = r.child("ground_truth");
  gt.read("voxel_size_m", &c.ground_truth.voxel_size_m);
  gt.finish();
  readCamera(r.child("camera"), &c.camera);
  readSimulator(r.child("simulator"), &c.simulator);
  readMapping(r.child("mapping"), &c.mapping);
  readSsc(r.child("ssc"), &c.ssc);
  readFusion(r.child("fusion"), &c.fusion);
  r.read("approach", &c.approach);
  readPlanner(r.child("planner"), &c.planner);
  YamlReader ep = r.child("episode");
  ep.read("duration_s", &c.episode.duration_s);
  ep.read("eval_period_s", &c.episode.eval_period_s);
  ep.finish();
  YamlReader snap = r.child("snapshot");
  snap.read("top_down_width_px", &c.snapshot.top_down_width_px);
  snap.finish();
  r.finish();
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return c;
}

ForesightConfig loadConfig(const std::filesystem::path& path) {
  ForesightConfig c = parseConfig(internal::readConfigText(path), path.string());
  // A weight file named relative to the config is found next to it, wherever the run starts.
  c.ssc.network.weights = internal::resolveAgainst(path.parent_path(), c.ssc.network.weights);
  return c;
}

std::string configToYaml(const ForesightConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  const HouseGeneratorConfig& g = c.scene.generator;
  out << YAML::Key << "scene" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "file" << YAML::Value << c.scene.file;
  out << YAML::Key << "seed" << YAML::Value << c.scene.seed;
  out << YAML::Key << "preset" << YAML::Value << std::string(housePresetName(g.preset));
  out << YAML::Key << "size_scale" << YAML::Value << g.size_scale;
  out << YAML::Key << "min_ceiling_height_m" << YAML::Value << g.min_ceiling_height_m;
  out << YAML::Key << "max_ceiling_height_m" << YAML::Value << g.max_ceiling_height_m;
  out << YAML::Key << "exterior_wall_thickness_m" << YAML::Value << g.exterior_wall_thickness_m;
  out << YAML::Key << "interior_wall_thickness_m" << YAML::Value << g.interior_wall_thickness_m;
  out << YAML::Key << "door_width_m" << YAML::Value << g.door_width_m;
  out << YAML::Key << "door_height_m" << YAML::Value << g.door_height_m;
  out << YAML::Key << "furniture_density" << YAML::Value << g.furniture_density;
  out << YAML::Key << "small_objects_per_surface" << YAML::Value << g.small_objects_per_surface;
  out << YAML::Key << "start_clearance_m" << YAML::Value << g.start_clearance_m;
  out << YAML::Key << "min_start_height_m" << YAML::Value << g.min_start_height_m;
  out << YAML::Key << "max_start_height_m" << YAML::Value << g.max_start_height_m;
  out << YAML::EndMap;
  out << YAML::Key << "ground_truth" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "voxel_size_m" << YAML::Value << c.ground_truth.voxel_size_m;
  out << YAML::EndMap;
  const RgbdCameraConfig& cam = c.camera;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << cam.intrinsics.width;
  out << YAML::Key << "height" << YAML::Value << cam.intrinsics.height;
  out << YAML::Key << "hfov_deg" << YAML::Value
      << 2.0 * std::atan(0.5 * cam.intrinsics.width / cam.intrinsics.fx) / kDeg;
  out << YAML::Key << "rate_hz" << YAML::Value << cam.rate_hz;
  out << YAML::Key << "max_depth_m" << YAML::Value << cam.max_depth_m;
  out << YAML::Key << "num_threads" << YAML::Value << cam.num_threads;
  const Vec3d t = cam.T_B_C.translation();
  out << YAML::Key << "mount_position_m" << YAML::Value << YAML::Flow
      << std::vector<double>{t.x(), t.y(), t.z()};
  out << YAML::Key << "mount_rpy_deg" << YAML::Value << YAML::Flow << mountRpyDeg(cam.T_B_C);
  out << YAML::Key << "noise" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << cam.noise.enabled;
  out << YAML::Key << "sigma_a_m" << YAML::Value << cam.noise.sigma_a_m;
  out << YAML::Key << "sigma_b_per_m" << YAML::Value << cam.noise.sigma_b_per_m;
  out << YAML::Key << "sigma_z0_m" << YAML::Value << cam.noise.sigma_z0_m;
  out << YAML::Key << "dropout_start_deg" << YAML::Value << cam.noise.dropout_start_deg;
  out << YAML::Key << "dropout_full_deg" << YAML::Value << cam.noise.dropout_full_deg;
  out << YAML::EndMap << YAML::EndMap;
  emitSimulator(out, c.simulator);
  emitMapping(out, c.mapping);
  emitSsc(out, c.ssc);
  emitFusion(out, c.fusion);
  out << YAML::Key << "approach" << YAML::Value << c.approach;
  emitPlanner(out, c.planner);
  out << YAML::Key << "episode" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "duration_s" << YAML::Value << c.episode.duration_s;
  out << YAML::Key << "eval_period_s" << YAML::Value << c.episode.eval_period_s;
  out << YAML::EndMap;
  out << YAML::Key << "snapshot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "top_down_width_px" << YAML::Value << c.snapshot.top_down_width_px;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace foresight
