#include "foresight/render/offscreen_renderer.h"

#include <cstdlib>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace foresight {

RenderView RenderView::topDown(const Aabb& region, int width_px) {
  RenderView view;
  view.projection = Projection::kOrthographic;
  const double margin = 0.02 * std::max(region.size().x(), region.size().y());
  const double w_m = region.size().x() + 2 * margin, h_m = region.size().y() + 2 * margin;
  view.ortho_m_per_px = w_m / width_px;
  view.intrinsics.width = width_px;
  view.intrinsics.height = std::max(8, int(std::ceil(h_m / view.ortho_m_per_px)));
  view.intrinsics.cx = 0.5 * view.intrinsics.width;
  view.intrinsics.cy = 0.5 * view.intrinsics.height;
  view.intrinsics.fx = view.intrinsics.fy = 1.0;
  Mat3d R_W_C;
  R_W_C << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  view.T_W_C.linear() = R_W_C;
  const Vec3d c = region.center();
  view.T_W_C.translation() = Vec3d(c.x(), c.y(), region.max.z() + 1.0);
  view.near_m = 0.01;
  view.far_m = region.size().z() + 2.0;
  return view;
}

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position_w;
layout(location = 1) in vec3 normal_w;
layout(location = 2) in vec3 color;
uniform mat4 view_from_world;
uniform mat4 clip_from_view;
out vec3 v_color;
out vec3 v_normal_w;
out vec3 v_position_c;
void main() {
  vec4 p_c = view_from_world * vec4(position_w, 1.0);
  v_position_c = p_c.xyz;
  v_normal_w = normal_w;
  v_color = color;
  gl_Position = clip_from_view * p_c;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_color;
in vec3 v_normal_w;
in vec3 v_position_c;
uniform int orthographic;
uniform mat3 world_from_view_rot;
layout(location = 0) out vec4 out_color;
layout(location = 1) out float out_depth;
void main() {
  vec3 n = normalize(v_normal_w);
  vec3 light_w = orthographic == 1 ? normalize(vec3(0.3, 0.5, 1.0))
                                   : normalize(world_from_view_rot * v_position_c);
  float s = 0.35 + 0.65 * abs(dot(n, light_w));
  out_color = vec4(v_color * s, 1.0);
  out_depth = v_position_c.z;
}
)";

GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log);
  }
  return s;
}

}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> window;  // OSMesa's default framebuffer (unused; we draw into the FBO)
  int width = 0, height = 0;
  GLuint program = 0, vao = 0, vbo = 0;
  GLuint fbo = 0, color_rb = 0, depth_value_rb = 0, depth_rb = 0;

  void makeCurrent(int w, int h) {
    if (w == width && h == height) return;
    window.assign(size_t(w) * size_t(h) * 4, 0);
    if (!OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, w, h)) {
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
    }
    width = w;
    height = h;
    if (fbo) {
      glDeleteFramebuffers(1, &fbo);
      GLuint rbs[3] = {color_rb, depth_value_rb, depth_rb};
      glDeleteRenderbuffers(3, rbs);
    }
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto attach = [&](GLenum format, GLenum attachment) {
      GLuint rb;
      glGenRenderbuffers(1, &rb);
      glBindRenderbuffer(GL_RENDERBUFFER, rb);
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
      return rb;
    };
    color_rb = attach(GL_RGBA8, GL_COLOR_ATTACHMENT0);
    depth_value_rb = attach(GL_R32F, GL_COLOR_ATTACHMENT1);
    depth_rb = attach(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: framebuffer incomplete");
    }
  }

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {
  // Mesa keeps compiled shaders in ~/.cache/mesa_shader_cache: a write outside every output
  // folder, for a few shaders that compile in milliseconds. Off, unless the user chose.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", /*overwrite=*/0);
  setenv("MESA_GLSL_CACHE_DISABLE", "true", /*overwrite=*/0);  // the name before Mesa 22
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw std::runtime_error("renderer: cannot create an OSMesa GL 3.3 context");
  impl_->makeCurrent(64, 64);
  GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  impl_->program = glCreateProgram();
  glAttachShader(impl_->program, vs);
  glAttachShader(impl_->program, fs);
  glLinkProgram(impl_->program);
  GLint ok = 0;
  glGetProgramiv(impl_->program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader link failed");
  glDeleteShader(vs);
  glDeleteShader(fs);
  glGenVertexArrays(1, &impl_->vao);
  glGenBuffers(1, &impl_->vbo);
}

OffscreenRenderer::~OffscreenRenderer() = default;

RenderedImage OffscreenRenderer::render(const std::vector<ColoredMesh>& meshes,
                                        const RenderView& view, Rgb background) {
  const int W = view.intrinsics.width, H = view.intrinsics.height;
  impl_->makeCurrent(W, H);

  // Unshared vertices with flat normals: position, normal, colour.
  std::vector<float> data;
  size_t count = 0;
  for (const auto& cm : meshes) count += cm.mesh->triangles.size();
  data.reserve(count * 27);
  for (const auto& cm : meshes) {
    const float r = cm.color.r / 255.f, g = cm.color.g / 255.f, b = cm.color.b / 255.f;
    for (const auto& t : cm.mesh->triangles) {
      const Vec3f& a = cm.mesh->vertices[t[0]];
      const Vec3f& bb = cm.mesh->vertices[t[1]];
      const Vec3f& c = cm.mesh->vertices[t[2]];
      Vec3f n = (bb - a).cross(c - a);
      if (n.norm() > 0) n.normalize();
      for (const Vec3f* p : {&a, &bb, &c}) {
        data.insert(data.end(), {p->x(), p->y(), p->z(), n.x(), n.y(), n.z(), r, g, b});
      }
    }
  }

  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  glViewport(0, 0, W, H);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const float bg[4] = {background.r / 255.f, background.g / 255.f, background.b / 255.f, 1.f};
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, bg);
  glClearBufferfv(GL_COLOR, 1, zero);
  glClear(GL_DEPTH_BUFFER_BIT);

  glUseProgram(impl_->program);
  const Eigen::Matrix4f view_from_world = view.T_W_C.inverse().matrix().cast<float>();
  Eigen::Matrix4f clip = Eigen::Matrix4f::Zero();
  const double n = view.near_m, f = view.far_m;
  const auto& K = view.intrinsics;
  if (view.projection == RenderView::Projection::kPerspective) {
    clip(0, 0) = float(2 * K.fx / W);
    clip(0, 2) = float(2 * K.cx / W - 1);
    clip(1, 1) = float(-2 * K.fy / H);
    clip(1, 2) = float(1 - 2 * K.cy / H);
    clip(2, 2) = float((f + n) / (f - n));
    clip(2, 3) = float(-2 * f * n / (f - n));
    clip(3, 2) = 1.f;
  } else {
    const double s = view.ortho_m_per_px;
    clip(0, 0) = float(2 / (W * s));
    clip(0, 3) = float(2 * K.cx / W - 1);
    clip(1, 1) = float(-2 / (H * s));
    clip(1, 3) = float(1 - 2 * K.cy / H);
    clip(2, 2) = float(2 / (f - n));
    clip(2, 3) = float(-(f + n) / (f - n));
    clip(3, 3) = 1.f;
  }
  const Eigen::Matrix3f world_from_view_rot = view.T_W_C.linear().cast<float>();
  glUniformMatrix4fv(glGetUniformLocation(impl_->program, "view_from_world"), 1, GL_FALSE,
                     view_from_world.data());
  glUniformMatrix4fv(glGetUniformLocation(impl_->program, "clip_from_view"), 1, GL_FALSE,
                     clip.data());
  glUniformMatrix3fv(glGetUniformLocation(impl_->program, "world_from_view_rot"), 1, GL_FALSE,
                     world_from_view_rot.data());
  glUniform1i(glGetUniformLocation(impl_->program, "orthographic"),
              view.projection == RenderView::Projection::kOrthographic ? 1 : 0);

  glBindVertexArray(impl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
               GL_STREAM_DRAW);
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                          reinterpret_cast<void*>(size_t(a) * 3 * sizeof(float)));
  }
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(count * 3));

  RenderedImage out;
  out.color = ColorImage(W, H);
  out.depth = DepthImage(W, H);
  std::vector<uint8_t> rgba(size_t(W) * H * 4);
  std::vector<float> depth(size_t(W) * H);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, W, H, GL_RED, GL_FLOAT, depth.data());
  glFinish();
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("renderer: OpenGL error");
  for (int row = 0; row < H; ++row) {
    const int v = H - 1 - row;  // GL rows start at the bottom
    for (int u = 0; u < W; ++u) {
      const size_t k = size_t(row) * W + u;
      out.color.at(u, v) = {rgba[4 * k], rgba[4 * k + 1], rgba[4 * k + 2]};
      out.depth.at(u, v) = depth[k];
    }
  }
  return out;
}

}  // namespace foresight
