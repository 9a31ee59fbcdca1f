#include "foresight/sim/rgbd_camera.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "foresight/common/check.h"

namespace foresight {

Transform defaultCameraMount() {
  Transform T_B_C = Transform::Identity();
  Mat3d R_B_C;
  // Columns: camera x (right) = -body y, camera y (down) = -body z, camera z (forward) = body x.
  R_B_C << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_B_C.linear() = R_B_C;
  T_B_C.translation() = Vec3d(0.3, 0.0, 0.0);
  return T_B_C;
}

void RgbdCameraConfig::validate(const std::string& prefix) const {
  intrinsics.validate(prefix + ".intrinsics");
  requireInRange(prefix + ".rate_hz", rate_hz, 0.1, 100.0);
  requireInRange(prefix + ".max_depth_m", max_depth_m, 0.5, 100.0);
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
  noise.validate(prefix + ".noise");
  if (!T_B_C.matrix().allFinite()) throwInvalid(prefix + ".T_B_C", "is not finite");
}

struct RgbdCamera::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Rgb> colors;
  std::vector<uint8_t> labels;
  std::string error;
  // Kept for the camera's life: a fresh arena per frame cost its threads' start-up every frame.
  std::unique_ptr<tbb::task_arena> arena;
  TraceMode native = TraceMode::kPacket16;  // what TraceMode::kAuto traces with

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Embree reports errors through a callback; the message is kept and thrown after the build.
void onEmbreeError(void* user, RTCError code, const char* message) {
  auto* error = static_cast<std::string*>(user);
  *error = "embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

constexpr int kTile = 4;  // 4x4 pixels per tile: one rtcIntersect16, two 8s or four 4s

// Lane k of a packet: a ray from o along d (unnormalised, camera z = 1) up to tfar, no hit yet.
template <typename RayHit>
void setPacketRay(RayHit* rh, int k, const Vec3f& o, const Vec3f& d, float tfar) {
  rh->ray.org_x[k] = o.x();
  rh->ray.org_y[k] = o.y();
  rh->ray.org_z[k] = o.z();
  rh->ray.dir_x[k] = d.x();
  rh->ray.dir_y[k] = d.y();
  rh->ray.dir_z[k] = d.z();
  rh->ray.tnear[k] = 0.0f;
  rh->ray.tfar[k] = tfar;
  rh->ray.mask[k] = 0xFFFFFFFFu;
  rh->ray.time[k] = 0.0f;
  rh->ray.flags[k] = 0;
  rh->hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  rh->hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

template <int W>
struct PacketTraits;
template <>
struct PacketTraits<4> {
  using RayHit = RTCRayHit4;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) {
    rtcIntersect4(valid, s, c, r);
  }
};
template <>
struct PacketTraits<8> {
  using RayHit = RTCRayHit8;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) {
    rtcIntersect8(valid, s, c, r);
  }
};
template <>
struct PacketTraits<16> {
  using RayHit = RTCRayHit16;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) {
    rtcIntersect16(valid, s, c, r);
  }
};

}  // namespace

RgbdCamera::RgbdCamera(const Scene& scene, const RgbdCameraConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {
  config_.validate("camera");
  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw std::runtime_error("camera: cannot create the Embree device");
  rtcSetDeviceErrorFunction(impl_->device, onEmbreeError, &impl_->error);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), o.mesh.vertices.size()));
    for (size_t k = 0; k < o.mesh.vertices.size(); ++k) {
      v[3 * k + 0] = o.mesh.vertices[k].x();
      v[3 * k + 1] = o.mesh.vertices[k].y();
      v[3 * k + 2] = o.mesh.vertices[k].z();
    }
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             o.mesh.triangles.size()));
    for (size_t k = 0; k < o.mesh.triangles.size(); ++k) {
      for (int j = 0; j < 3; ++j) t[3 * k + j] = unsigned(o.mesh.triangles[k][j]);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(impl_->scene, g, unsigned(i));
    rtcReleaseGeometry(g);
    impl_->colors.push_back(o.color);
    impl_->labels.push_back(uint8_t(o.semantic_class));
  }
  rtcCommitScene(impl_->scene);
  if (!impl_->error.empty()) throw std::runtime_error("camera: " + impl_->error);
  impl_->arena = std::make_unique<tbb::task_arena>(config_.num_threads);
  // Embree emulates a packet wider than the CPU's vectors (16 rays on AVX2 runs as two 8s with
  // extra bookkeeping): trace with the widest native packet.
  auto native = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(impl_->device, p) != 0; };
  if (native(RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) {
    impl_->native = TraceMode::kPacket16;
  } else if (native(RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) {
    impl_->native = TraceMode::kPacket8;
  } else if (native(RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) {
    impl_->native = TraceMode::kPacket4;
  }
}

RgbdCamera::~RgbdCamera() = default;

RgbdFrame RgbdCamera::render(const Transform& T_W_C, uint64_t noise_seed, uint64_t frame_index,
                             TraceMode mode) const {
  RgbdFrame frame;
  renderInto(T_W_C, noise_seed, frame_index, &frame, mode);
  return frame;
}

namespace {
template <typename T>
void ensureSize(Image<T>* image, int width, int height) {
  if (image->width == width && image->height == height) return;
  *image = Image<T>(width, height);
}
}  // namespace

void RgbdCamera::renderInto(const Transform& T_W_C, uint64_t noise_seed, uint64_t frame_index,
                            RgbdFrame* out, TraceMode mode, RgbdChannels channels) const {
  if (mode == TraceMode::kAuto) mode = impl_->native;
  const CameraIntrinsics& K = config_.intrinsics;
  RgbdFrame& frame = *out;
  frame.T_W_C = T_W_C;
  // Every pixel is written below, so buffers are reused as they are (no fill, no page faults:
  // allocating and zeroing four fresh images cost more than Embree's tracing).
  ensureSize(&frame.depth, K.width, K.height);
  ensureSize(&frame.color, K.width, K.height);
  const bool ids = channels == RgbdChannels::kAll;
  if (ids) {
    ensureSize(&frame.labels, K.width, K.height);
    ensureSize(&frame.object_ids, K.width, K.height);
  } else {  // not written: empty, so that nothing reads another frame's labels
    frame.labels = LabelImage();
    frame.object_ids = ObjectIdImage();
  }

  // Ray directions in float: d(u, v) = x_u * R.col(0) + y_v * R.col(1) + R.col(2), with the
  // pixel terms tabulated once per frame (this loop runs 300k times a frame).
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Vec3f c0 = R.col(0), c1 = R.col(1), c2 = R.col(2);
  std::vector<float> xs(size_t(K.width)), ys(size_t(K.height));
  for (int u = 0; u < K.width; ++u) xs[size_t(u)] = float((u + 0.5 - K.cx) / K.fx);
  for (int v = 0; v < K.height; ++v) ys[size_t(v)] = float((v + 0.5 - K.cy) / K.fy);
  auto direction = [&](int u, int v) { return Vec3f(xs[size_t(u)] * c0 + ys[size_t(v)] * c1 + c2); };
  const Vec3f o = T_W_C.translation().cast<float>();
  const float tfar = float(config_.max_depth_m);
  const int tiles_x = (K.width + kTile - 1) / kTile;
  const int tiles_y = (K.height + kTile - 1) / kTile;
  const Impl& impl = *impl_;

  const DepthNoiseModel noise(config_.noise);
  const Hash64Prefix frame_hash(noise_seed, frame_index);
  auto invalid = [&](int u, int v) {
    frame.depth.at(u, v) = 0.0f;
    frame.color.at(u, v) = Rgb{};
    if (!ids) return;
    frame.labels.at(u, v) = kUnknownLabel;
    frame.object_ids.at(u, v) = -1;
  };
  // |cos| of the incidence angle of a ray with direction d (camera z = 1) on normal n.
  auto incidence = [](const Vec3f& d, float ngx, float ngy, float ngz) {
    const Vec3f n(ngx, ngy, ngz);
    const float nd = n.squaredNorm() * d.squaredNorm();
    return nd > 0.0f ? std::abs(n.dot(d)) / std::sqrt(nd) : 1.0f;
  };
  // Writes a hit's pixel; `depth` is the noisy depth (0: dropped).
  auto write = [&](int u, int v, float depth, unsigned geom, float cos_inc) {
    if (depth <= 0.0f || depth >= tfar) return invalid(u, v);
    frame.depth.at(u, v) = depth;
    const Rgb c = impl.colors[geom];
    const float s = 0.35f + 0.65f * cos_inc;
    frame.color.at(u, v) = {uint8_t(c.r * s), uint8_t(c.g * s), uint8_t(c.b * s)};
    if (!ids) return;
    frame.labels.at(u, v) = impl.labels[geom];
    frame.object_ids.at(u, v) = int32_t(geom);
  };
  auto pixelIndex = [&](int u, int v) { return uint64_t(v) * uint64_t(K.width) + uint64_t(u); };

  // One packet of W = tw x th pixels at (u0, v0) through rtcIntersect4/8/16.
  auto tracePacket = [&](auto width, int u0, int v0, int tw, RTCIntersectContext* context) {
    constexpr int W = decltype(width)::value;
    using RayHit = typename PacketTraits<W>::RayHit;
    alignas(64) RayHit rh;
    alignas(64) int valid[W];
    Vec3f dirs[W];
    for (int k = 0; k < W; ++k) {
      const int u = std::min(u0 + k % tw, K.width - 1), v = std::min(v0 + k / tw, K.height - 1);
      valid[k] = (u0 + k % tw < K.width && v0 + k / tw < K.height) ? -1 : 0;
      dirs[k] = direction(u, v);
      setPacketRay(&rh, k, o, dirs[k], tfar);
    }
    PacketTraits<W>::intersect(valid, impl.scene, context, &rh);
    // The packet's hits are noised together (one call, no per-pixel calls), then written.
    float depth[W], cosine[W];
    uint64_t pixel[W];
    int lane[W], hits = 0;
    for (int k = 0; k < W; ++k) {
      if (!valid[k]) continue;
      const int u = u0 + k % tw, v = v0 + k / tw;
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID || !(rh.ray.tfar[k] < tfar)) {
        invalid(u, v);
        continue;
      }
      depth[hits] = rh.ray.tfar[k];
      cosine[hits] = incidence(dirs[k], rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
      pixel[hits] = pixelIndex(u, v);
      lane[hits++] = k;
    }
    noise.apply(hits, depth, cosine, pixel, frame_hash);
    for (int i = 0; i < hits; ++i) {
      const int k = lane[i];
      write(u0 + k % tw, v0 + k / tw, depth[i], rh.hit.geomID[k], cosine[i]);
    }
  };

  auto traceTile = [&](int tile) {
    // Embree wants flush-to-zero and denormals-are-zero on every tracing thread: denormal
    // handling otherwise slows traversal. Set per tile since TBB may run it on any thread.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    const int u0 = (tile % tiles_x) * kTile, v0 = (tile / tiles_x) * kTile;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    switch (mode) {
      case TraceMode::kPacket16:
        tracePacket(std::integral_constant<int, 16>{}, u0, v0, 4, &context);
        return;
      case TraceMode::kPacket8:  // the 4x4 tile as two 4x2 packets
        tracePacket(std::integral_constant<int, 8>{}, u0, v0, 4, &context);
        tracePacket(std::integral_constant<int, 8>{}, u0, v0 + 2, 4, &context);
        return;
      case TraceMode::kPacket4:  // four 2x2 packets
        for (int q = 0; q < 4; ++q) {
          tracePacket(std::integral_constant<int, 4>{}, u0 + 2 * (q % 2), v0 + 2 * (q / 2), 2,
                      &context);
        }
        return;
      case TraceMode::kAuto:
      case TraceMode::kSingle:
        break;
    }
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (int k = 0; k < 16; ++k) {
      const int u = u0 + k % kTile, v = v0 + k / kTile;
      if (u >= K.width || v >= K.height) continue;
      const Vec3f d = direction(u, v);
      RTCRayHit rh;
      rh.ray.org_x = o.x();
      rh.ray.org_y = o.y();
      rh.ray.org_z = o.z();
      rh.ray.dir_x = d.x();
      rh.ray.dir_y = d.y();
      rh.ray.dir_z = d.z();
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = tfar;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.time = 0.0f;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl.scene, &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || !(rh.ray.tfar < tfar)) {
        invalid(u, v);
        continue;
      }
      const float cos_inc = incidence(d, rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
      write(u, v, noise.apply(rh.ray.tfar, cos_inc, frame_hash, pixelIndex(u, v)), rh.hit.geomID,
            cos_inc);
    }
  };

  const int tiles = tiles_x * tiles_y;
  if (config_.num_threads == 1) {  // no task arena: nothing to schedule
    const unsigned int csr = _mm_getcsr();
    for (int tile = 0; tile < tiles; ++tile) traceTile(tile);
    _mm_setcsr(csr);  // the caller's floating-point mode is not ours to change
    return;
  }
  const unsigned int csr = _mm_getcsr();
  impl.arena->execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 16), [&](const tbb::blocked_range<int>& r) {
      for (int tile = r.begin(); tile != r.end(); ++tile) traceTile(tile);
    });
  });
  _mm_setcsr(csr);
}

TraceMode RgbdCamera::nativeMode() const { return impl_->native; }

int64_t RgbdCamera::traceBare(const Transform& T_W_C) const {
  const CameraIntrinsics& K = config_.intrinsics;
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Vec3f c0 = R.col(0), c1 = R.col(1), c2 = R.col(2), o = T_W_C.translation().cast<float>();
  const float tfar = float(config_.max_depth_m);
  const unsigned int csr = _mm_getcsr();
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  int64_t hits = 0;
  // 4x2 packets (8 rays: AVX2's native width; on AVX-512 Embree runs them at half width).
  for (int v0 = 0; v0 < K.height; v0 += 2) {
    for (int u0 = 0; u0 < K.width; u0 += 4) {
      alignas(32) RTCRayHit8 rh;
      alignas(32) int valid[8];
      for (int k = 0; k < 8; ++k) {
        const int u = u0 + k % 4, v = v0 + k / 4;
        valid[k] = (u < K.width && v < K.height) ? -1 : 0;
        const Vec3f d = float((u + 0.5 - K.cx) / K.fx) * c0 + float((v + 0.5 - K.cy) / K.fy) * c1 + c2;
        setPacketRay(&rh, k, o, d, tfar);
      }
      rtcIntersect8(valid, impl_->scene, &context, &rh);
      for (int k = 0; k < 8; ++k) hits += valid[k] && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
  }
  _mm_setcsr(csr);
  return hits;
}

}  // namespace foresight
