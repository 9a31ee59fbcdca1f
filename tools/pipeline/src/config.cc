#include "foresight/pipeline/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "foresight/common/check.h"
#include "foresight/common/atomic_file.h"
#include "foresight/io/yaml_archive.h"
#include "foresight/io/yaml_reader.h"
#include "foresight/io/scene_io.h"
#include "foresight/scenes/house_generator.h"

namespace foresight {

using io::YamlReader;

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
  requireInRange(prefix + ".early_window_s", early_window_s, 1.0, 1e6);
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
  approachByName(approach, "approach");
  effectivePlanner().validate("planner");
  episode.validate("episode");
  if (needsPrediction() && !ssc.network.enabled()) {
    throwInvalid("ssc.model", "approach '" + approach + "' with gain set '" +
                                  gainSetName(planner.gain.set) +
                                  "' needs a scene-completion model; allowed: " +
                                  sceneCompletionModelNames());
  }
  snapshot.validate("snapshot");
}

bool ForesightConfig::needsPrediction() const {
  return approachByName(approach, "approach").usesPrediction() ||
         planner.gain.set != GainSet::kConventional;
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// Camera mount as position + roll/pitch/yaw of the camera's viewing direction in the body frame
// (all zero: looking along body x), composed with the optical-axis convention.
Transform mountFrom(const Vec3d& position, const Vec3d& rpy_deg) {
  Transform T = defaultCameraMount();
  const Mat3d R_B_view = (Eigen::AngleAxisd(rpy_deg[2] * kDeg, Vec3d::UnitZ()) *
                          Eigen::AngleAxisd(rpy_deg[1] * kDeg, Vec3d::UnitY()) *
                          Eigen::AngleAxisd(rpy_deg[0] * kDeg, Vec3d::UnitX()))
                             .toRotationMatrix();
  T.linear() = R_B_view * defaultCameraMount().linear();
  T.translation() = position;
  return T;
}

Vec3d mountRpyDeg(const Transform& T_B_C) {
  const Mat3d R = T_B_C.linear() * defaultCameraMount().linear().transpose();
  const Vec3d ypr = R.eulerAngles(2, 1, 0);
  return Vec3d(ypr[2] / kDeg, ypr[1] / kDeg, ypr[0] / kDeg);
}

}  // namespace

// ---- The field lists: the one place each YAML key is written (read and emitted alike). ----

template <typename A>
void visitFields(A& a, HouseGeneratorConfig& g) {
  a("preset", &g.preset, kHousePresetNames);
  a("size_scale", &g.size_scale);
  a("min_ceiling_height_m", &g.min_ceiling_height_m);
  a("max_ceiling_height_m", &g.max_ceiling_height_m);
  a("exterior_wall_thickness_m", &g.exterior_wall_thickness_m);
  a("interior_wall_thickness_m", &g.interior_wall_thickness_m);
  a("door_width_m", &g.door_width_m);
  a("door_height_m", &g.door_height_m);
  a("furniture_density", &g.furniture_density);
  a("small_objects_per_surface", &g.small_objects_per_surface);
  a("start_clearance_m", &g.start_clearance_m);
  a("min_start_height_m", &g.min_start_height_m);
  a("max_start_height_m", &g.max_start_height_m);
}

template <typename A>
void visitFields(A& a, SceneSourceConfig& s) {
  a("file", &s.file);
  a("seed", &s.seed);
  a.inlined(&s.generator);  // scene.preset, scene.size_scale, ...: validated with prefix "scene"
}

template <typename A>
void visitFields(A& a, GroundTruthConfig& g) {
  a("voxel_size_m", &g.voxel_size_m);
}

template <typename A>
void visitFields(A& a, DepthNoiseConfig& n) {
  a("enabled", &n.enabled);
  a("sigma_a_m", &n.sigma_a_m);
  a("sigma_b_per_m", &n.sigma_b_per_m);
  a("sigma_z0_m", &n.sigma_z0_m);
  a("dropout_start_deg", &n.dropout_start_deg);
  a("dropout_full_deg", &n.dropout_full_deg);
}

// The camera is written as image size, horizontal field of view and mount angles; it is stored
// as intrinsics and T_B_C.
template <typename A>
void visitFields(A& a, RgbdCameraConfig& c) {
  int width = c.intrinsics.width, height = c.intrinsics.height;
  double hfov_deg = 2.0 * std::atan(0.5 * width / c.intrinsics.fx) / kDeg;
  Vec3d position = c.T_B_C.translation(), rpy_deg = mountRpyDeg(c.T_B_C);
  a("width", &width);
  a("height", &height);
  a("hfov_deg", &hfov_deg);
  a("rate_hz", &c.rate_hz);
  a("max_depth_m", &c.max_depth_m);
  a("num_threads", &c.num_threads);
  a("mount_position_m", &position);
  a("mount_rpy_deg", &rpy_deg);
  a.section("noise", &c.noise);
  if constexpr (A::kReading) {
    const YamlReader& r = a.reader();
    requireInRange(r.file() + ": " + r.field("hfov_deg"), hfov_deg, 10.0, 170.0);
    requireInRange(r.file() + ": " + r.field("width"), width, 8, 8192);
    requireInRange(r.file() + ": " + r.field("height"), height, 8, 8192);
    // On the vehicle: a mount metres away (or at 1e308) rendered from a point the body never is.
    for (int k = 0; k < 3; ++k) {
      requireInRange(r.file() + ": " + r.field("mount_position_m") + "[" + std::to_string(k) + "]",
                     position[k], -1.0, 1.0);
    }
    c.intrinsics = CameraIntrinsics::fromHorizontalFov(width, height, hfov_deg * kDeg);
    c.T_B_C = mountFrom(position, rpy_deg);
  }
}

template <typename A>
void visitFields(A& a, QuadrotorConfig& q) {
  a("mass_kg", &q.mass_kg);
  a("inertia_kgm2", &q.inertia_kgm2);
  a("arm_length_m", &q.arm_length_m);
  a("thrust_coefficient", &q.thrust_coefficient);
  a("torque_coefficient", &q.torque_coefficient);
  a("max_rotor_speed_rad_s", &q.max_rotor_speed_rad_s);
  a("min_rotor_speed_rad_s", &q.min_rotor_speed_rad_s);
  a("motor_time_constant_up_s", &q.motor_time_constant_up_s);
  a("motor_time_constant_down_s", &q.motor_time_constant_down_s);
  a("rotor_drag_coefficient", &q.rotor_drag_coefficient);
  a("collision_radius_m", &q.collision_radius_m);
}

template <typename A>
void visitFields(A& a, Se3ControllerConfig& k) {
  a("position_gain", &k.position_gain);
  a("velocity_gain", &k.velocity_gain);
  a("attitude_gain", &k.attitude_gain);
  a("angular_rate_gain", &k.angular_rate_gain);
  a("max_position_error_m", &k.max_position_error_m);
  a("max_tilt_deg", &k.max_tilt_deg);
  a("min_vertical_accel_g", &k.min_vertical_accel_g);
  a("max_desired_rate_rad_s", &k.max_desired_rate_rad_s);
  a("drag_feedforward", &k.drag_feedforward);
}

template <typename A>
void visitFields(A& a, SimulatorConfig& s) {
  a("physics_dt_s", &s.physics_dt_s);
  a("collision_policy", &s.collision_policy, kCollisionPolicyNames);
  a("collision_debounce_s", &s.collision_debounce_s);
  a.section("vehicle", &s.vehicle);
  a.section("controller", &s.controller);
}

template <typename A>
void visitFields(A& a, TsdfIntegratorConfig& c) {
  a("min_range_m", &c.min_range_m);
  a("max_range_m", &c.max_range_m);
  a("carve_beyond_max_range", &c.carve_beyond_max_range);
  a("weighting", &c.weighting, kTsdfWeightingNames);
  a("behind_surface_m", &c.behind_surface_m);
  a("weight_dropoff", &c.weight_dropoff);
  a("dropoff_epsilon_m", &c.dropoff_epsilon_m);
  a("max_weight", &c.max_weight);
  a("normal_projection", &c.normal_projection);
  a("surface_point_updates", &c.surface_point_updates);
  a("num_threads", &c.num_threads);
}

template <typename A>
void visitFields(A& a, MappingConfig& m) {
  a("truncation_m", &m.truncation_m);
  a("min_weight", &m.min_weight);
  a("occupied_distance_m", &m.occupied_distance_m);
  a("scoring_occupied_distance_m", &m.scoring_occupied_distance_m);
  a("hit_occupancy", &m.hit_occupancy);
  a.section("integrator", &m.integrator);
}

template <typename A>
void visitFields(A& a, SceneCompletionModelConfig& n) {
  a("model", &n.model);
  a("weights", &n.weights);
  a("num_threads", &n.num_threads);
}

template <typename A>
void visitFields(A& a, SscPlacementConfig& p) {
  a("forward_offset_m", &p.forward_offset_m);
  a("lateral_offset_m", &p.lateral_offset_m);
  a("floor_voxels_below", &p.floor_voxels_below);
}

template <typename A>
void visitFields(A& a, SscEncoderConfig& e) {
  a("margin_m", &e.margin_m);
  a("min_depth_m", &e.min_depth_m);
  a("max_depth_m", &e.max_depth_m);
  a("sample_offset", &e.sample_offset);
  a("num_threads", &e.num_threads);
}

template <typename A>
void visitFields(A& a, SscGridEncoderConfig& g) {
  a("truncation_m", &g.truncation_m);
  a("min_depth_m", &g.min_depth_m);
  a("max_depth_m", &g.max_depth_m);
  a("num_threads", &g.num_threads);
}

template <typename A>
void visitFields(A& a, SscPredictorConfig& p) {
  a("view_min_range_m", &p.view_min_range_m);
  a("view_max_range_m", &p.view_max_range_m);
  a.section("placement", &p.placement);
  a.section("encoder", &p.encoder);
  a.section("grid_encoder", &p.grid_encoder);
}

// The network and the predictor share the `ssc` mapping (ssc.model, ssc.placement, ...); both
// validate with the prefix "ssc", so their messages name these keys.
template <typename A>
void visitFields(A& a, SscConfig& s) {
  a.inlined(&s.network);
  a("rate_hz", &s.rate_hz);
  a.inlined(&s.predictor);
}

template <typename A>
void visitFields(A& a, FusionConfig& f) {
  a("strategy", &f.strategy, kFusionStrategyNames);
  a("region", &f.region, kFusionRegionNames);
  a("p_occupied_const", &f.p_occupied_const);
  a("p_free_const", &f.p_free_const);
  a("p_scfusion", &f.p_scfusion);
  a("clamp_min_probability", &f.clamp_min_probability);
  a("clamp_max_probability", &f.clamp_max_probability);
  a("decay_distance_m", &f.decay_distance_m);
  a("confidence_threshold", &f.confidence_threshold);
}

template <typename A>
void visitFields(A& a, VehicleLimits& l) {
  a("max_speed_m_s", &l.max_speed_m_s);
  a("max_acceleration_m_s2", &l.max_acceleration_m_s2);
  a("max_yaw_rate_rad_s", &l.max_yaw_rate_rad_s);
  a("max_yaw_acceleration_rad_s2", &l.max_yaw_acceleration_rad_s2);
  a("min_duration_s", &l.min_duration_s);
}

// vehicle_radius_m is not a key: it is simulator.vehicle.collision_radius_m for every approach
// (ForesightConfig::effectivePlanner).
template <typename A>
void visitFields(A& a, TraversabilityConfig& t) {
  a("safety_margin_m", &t.safety_margin_m);
  a("clearing_radius_m", &t.clearing_radius_m);
  a("start_tolerance_m", &t.start_tolerance_m);
}

template <typename A>
void visitFields(A& a, ScxGainConfig& x) {
  a("predicted_occupied_weight", &x.predicted_occupied_weight);
  a("predicted_free_weight", &x.predicted_free_weight);
  a("unknown_weight", &x.unknown_weight);
  a("confidence_weighting", &x.confidence_weighting);
  a("occlusion", &x.occlusion, kGainOcclusionNames);
}

template <typename A>
void visitFields(A& a, GainConfig& g) {
  a("set", &g.set, kGainSetNames);
  a("alpha", &g.alpha);
  a("beta", &g.beta);
  a("gamma", &g.gamma);
  a("logit_max", &g.logit_max);
  a("max_range_m", &g.max_range_m);
  a("azimuth_step_deg", &g.azimuth_step_deg);
  a("elevation_rays", &g.elevation_rays);
  a.section("scx", &g.scx);
}

template <typename A>
void visitFields(A& a, FrontierRouteConfig& f) {
  a("cell_m", &f.cell_m);
  a("min_cluster_cells", &f.min_cluster_cells);
  a("min_distance_m", &f.min_distance_m);
  a("max_route_m", &f.max_route_m);
  a("reached_radius_m", &f.reached_radius_m);
  a("abandon_after_drops", &f.abandon_after_drops);
  a("retry_abandoned", &f.retry_abandoned);
  a("validate_legs", &f.validate_legs);
  a("max_route_searches", &f.max_route_searches);
  a("shift_cells", &f.shift_cells);
  a("sight_m", &f.sight_m);
  a("unknown_run", &f.unknown_run);
}

template <typename A>
void visitFields(A& a, PlannerConfig& p) {
  a("expansions_per_decision", &p.expansions_per_decision);
  a("max_extension_m", &p.max_extension_m);
  a("min_extension_m", &p.min_extension_m);
  a("density_radius_m", &p.density_radius_m);
  a("near_radius_m", &p.near_radius_m);
  a("crop_margin_m", &p.crop_margin_m);
  a("yaw_samples", &p.yaw_samples);
  a("min_height_m", &p.min_height_m);
  a("max_height_m", &p.max_height_m);
  a("min_value", &p.min_value);
  a("crumb_value", &p.crumb_value);
  a("crumb_near_goal_m", &p.crumb_near_goal_m);
  a("turns_before_route", &p.turns_before_route);
  a("stop_gain", &p.stop_gain, kStopGainNames);
  a("max_tree_nodes", &p.max_tree_nodes);
  a("global_sampling", &p.global_sampling);
  a("global_expansions_per_decision", &p.global_expansions_per_decision);
  a("frontier_routing", &p.frontier_routing);
  a.section("frontier_route", &p.frontier_route);
  a.section("traversability", &p.traversability);
  a.section("limits", &p.limits);
  a.section("gain", &p.gain);
}

template <typename A>
void visitFields(A& a, EpisodeConfig& e) {
  a("duration_s", &e.duration_s);
  a("eval_period_s", &e.eval_period_s);
  a("early_window_s", &e.early_window_s);
}

template <typename A>
void visitFields(A& a, SnapshotConfig& s) {
  a("top_down_width_px", &s.top_down_width_px);
}

template <typename A>
void visitFields(A& a, ForesightConfig& c) {
  a("seed", &c.seed);
  a.section("scene", &c.scene);
  a.section("ground_truth", &c.ground_truth);
  a.section("camera", &c.camera);
  a.section("simulator", &c.simulator);
  a.section("mapping", &c.mapping);
  a.section("ssc", &c.ssc);
  a.section("fusion", &c.fusion);
  a("approach", &c.approach);
  a.section("planner", &c.planner);
  a.section("episode", &c.episode);
  a.section("snapshot", &c.snapshot);
}

namespace {

ForesightConfig parseConfigNode(const YAML::Node& root, const std::string& source) {
  ForesightConfig c;
  io::readFields(YamlReader(root, source, ""), &c);
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return c;
}

}  // namespace

ForesightConfig parseConfig(const std::string& yaml_text, const std::string& source) {
  return parseConfigNode(io::parseYaml(yaml_text, source), source);
}

namespace {

// Keys whose default changed after they were introduced, with the value each was introduced at
// (the behaviour before the key). A config.yaml a record keeps that was written before the key
// existed lacks it: read back, it means that value, not today's default. A row is added with
// every change of a default whose key some committed record may lack.
struct IntroducedValue {
  std::vector<const char*> path;
  const char* value;
};
const IntroducedValue kIntroducedValues[] = {
    // 4 (a full turn) until session 21 (config/experiments/turn_abandon_check.yaml chose 1).
    {{"planner", "turns_before_route"}, "4"},
    // false (a route kept grid steps it could not cut a corner over unchecked) until session
    // 22 (config/experiments/legs_check.yaml chose true).
    {{"planner", "frontier_route", "validate_legs"}, "false"},
    // The stop rule until session 23 (config/experiments/route_shift.yaml chose stop value 300
    // with a crumb of 25, flown near the goal of the route that ended, and shifted route cells):
    // no crumb (min_value alone; records before session 17 lack the key), no crumb near the goal,
    // cells at their centres. min_value itself is in every record.
    {{"planner", "crumb_value"}, "-1"},
    {{"planner", "crumb_near_goal_m"}, "0"},
    {{"planner", "frontier_route", "shift_cells"}, "false"},
};

// Sets node[path[i]][path[i+1]]... to `value` where the record has no such key; a section that
// is not a map is left for the field reader to report.
void fillMissing(YAML::Node node, const std::vector<const char*>& path, size_t i,
                 const char* value) {
  if (!(node.IsMap() || node.IsNull())) return;
  if (i + 1 == path.size()) {
    if (!node[path[i]]) node[path[i]] = value;
    return;
  }
  if (!node[path[i]]) node[path[i]] = YAML::Node(YAML::NodeType::Map);
  fillMissing(node[path[i]], path, i + 1, value);
}

}  // namespace

ForesightConfig parseRecordedConfig(const std::string& yaml_text, const std::string& source) {
  YAML::Node root = io::parseYaml(yaml_text, source);
  for (const IntroducedValue& k : kIntroducedValues) fillMissing(root, k.path, 0, k.value);
  return parseConfigNode(root, source);
}

ForesightConfig loadConfig(const std::filesystem::path& path) {
  ForesightConfig c = parseConfig(io::readConfigText(path), path.string());
  // A weight file or a scene named relative to the config is found next to it, wherever the
  // run starts; made absolute, so that the config a record keeps still names the same files.
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  c.ssc.network.weights = io::resolveAgainst(dir, c.ssc.network.weights);
  c.scene.file = io::resolveAgainst(dir, c.scene.file);
  return c;
}

std::string configToYaml(const ForesightConfig& c) { return io::writeFields(c); }

Scene resolveScene(const SceneSourceConfig& source) {
  if (!source.file.empty()) return loadScene(source.file);
  return generateHouse(source.generator, source.seed);
}

}  // namespace foresight
