// OSMesa renderer: one VBO of world-space triangles with their base colour and (baked,
// per-face) Lambert lighting, one texture object per PNG, one shader.
#define GL_GLEXT_PROTOTYPES 1
#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/srgb.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ode_humanoid_sim {

PinholeCamera PinholeCamera::fromHorizontalFov(int width, int height, double hfov_rad) {
  if (width <= 0 || height <= 0 || !(hfov_rad > 0.0 && hfov_rad < M_PI))
    throw std::invalid_argument("PinholeCamera::fromHorizontalFov: bad size or field of view");
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& p) const {
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

Eigen::Matrix4d glProjection(const PinholeCamera& c) {
  // Window x_w = u + 0.5 (GL pixel centres are at half-integers, OpenCV's at integers),
  // x_ndc = 2 x_w / W - 1 = (2 fx X / Z + 2 cx + 1) / W - 1; the same for y with rows.
  const double n = c.near, f = c.far;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * c.fx / c.width;
  p(0, 2) = (2.0 * c.cx + 1.0) / c.width - 1.0;
  p(1, 1) = 2.0 * c.fy / c.height;
  p(1, 2) = (2.0 * c.cy + 1.0) / c.height - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

namespace {

// Every GL entry point we use, fetched from OSMesa itself: a libGL (glvnd) loaded into the
// same process by some other library would otherwise interpose its own gl* symbols, which
// dispatch to its (absent) context.
#define ODE_SIM_GL_FUNCTIONS(X)                                                             \
  X(glGetError) X(glGetString) X(glViewport) X(glEnable) X(glDisable) X(glCullFace)       \
  X(glFrontFace) X(glDepthFunc) X(glClearColor) X(glClearDepth) X(glClear) X(glPixelStorei) \
  X(glReadPixels) X(glFinish) X(glGenTextures) X(glDeleteTextures) X(glBindTexture)        \
  X(glTexImage2D) X(glTexParameteri) X(glActiveTexture) X(glGenerateMipmap)                \
  X(glGenSamplers) X(glDeleteSamplers) X(glBindSampler) X(glSamplerParameteri)             \
  X(glGenBuffers) X(glDeleteBuffers) X(glBindBuffer) X(glBufferData)                      \
  X(glGenVertexArrays) X(glDeleteVertexArrays) X(glBindVertexArray)                      \
  X(glEnableVertexAttribArray) X(glVertexAttribPointer) X(glDrawArrays)                  \
  X(glCreateShader) X(glShaderSource) X(glCompileShader) X(glGetShaderiv)                \
  X(glGetShaderInfoLog) X(glDeleteShader) X(glCreateProgram) X(glAttachShader)           \
  X(glBindAttribLocation) X(glBindFragDataLocation) X(glLinkProgram) X(glGetProgramiv)   \
  X(glGetProgramInfoLog) X(glDeleteProgram) X(glUseProgram) X(glGetUniformLocation)      \
  X(glUniform1i) X(glUniformMatrix4fv)

struct Gl {
#define ODE_SIM_GL_DECLARE(name) decltype(&::name) name = nullptr;
  ODE_SIM_GL_FUNCTIONS(ODE_SIM_GL_DECLARE)
#undef ODE_SIM_GL_DECLARE

  void load() {
#define ODE_SIM_GL_LOAD(name)                                                        \
  name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress(#name));              \
  if (!name) throw std::runtime_error("Renderer: OSMesa lacks " #name);
    ODE_SIM_GL_FUNCTIONS(ODE_SIM_GL_LOAD)
#undef ODE_SIM_GL_LOAD
  }
};

const char* kVertexShader = R"(#version 330
in vec3 a_position;
in vec2 a_uv;
in vec3 a_color;
in vec3 a_light;
uniform mat4 u_mvp;
out vec2 v_uv;
flat out vec3 v_color;
flat out vec3 v_light;
void main() {
  gl_Position = u_mvp * vec4(a_position, 1.0);
  v_uv = a_uv;
  v_color = a_color;
  v_light = a_light;
}
)";

const char* kFragmentShader = R"(#version 330
in vec2 v_uv;
flat in vec3 v_color;
flat in vec3 v_light;
uniform sampler2D u_texture;
uniform int u_textured;
out vec4 o_color;
vec3 srgbEncode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
void main() {
  vec3 base = v_color;
  if (u_textured != 0) {
    vec4 t = texture(u_texture, v_uv);
    base = mix(v_color, t.rgb, t.a);
  }
  o_color = vec4(srgbEncode(base * v_light), 1.0);
}
)";

enum Attribute : GLuint { kPosition = 0, kUv = 1, kColor = 2, kLight = 3 };

struct Vertex {
  float position[3];
  float uv[2];
  float color[3];
  float light[3];
};

// A texture as RGBA8 rows, top row first.
cv::Mat loadRgba(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) return img;
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U) return cv::Mat();
  cv::Mat rgba;
  switch (img.channels()) {
    case 1: cv::cvtColor(img, rgba, cv::COLOR_GRAY2RGBA); break;
    case 3: cv::cvtColor(img, rgba, cv::COLOR_BGR2RGBA); break;
    case 4: cv::cvtColor(img, rgba, cv::COLOR_BGRA2RGBA); break;
    default: return cv::Mat();
  }
  return rgba.isContinuous() ? rgba : rgba.clone();
}

}  // namespace

struct Renderer::Impl {
  int width, height;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> color_buffer;  // OSMesa's own framebuffer, RGBA
  Gl gl;
  GLuint program = 0, vao = 0, vbo = 0;
  GLint u_mvp = -1, u_texture = -1, u_textured = -1;
  GLuint sampler_repeat = 0, sampler_clamp = 0;
  std::vector<GLuint> textures;
  struct Batch {
    GLuint texture;  // 0: plain colour
    bool repeat;
    GLint first;
    GLsizei count;
  };
  std::vector<Batch> batches;
  std::size_t box_count = 0, vertex_count = 0;
  std::array<float, 3> clear_color{{0.f, 0.f, 0.f}};

  void makeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, color_buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
  }

  GLuint compile(GLenum type, const char* source) {
    GLuint s = gl.glCreateShader(type);
    gl.glShaderSource(s, 1, &source, nullptr);
    gl.glCompileShader(s);
    GLint ok = 0;
    gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048];
      gl.glGetShaderInfoLog(s, sizeof log, nullptr, log);
      gl.glDeleteShader(s);
      throw std::runtime_error(std::string("Renderer: shader does not compile: ") + log);
    }
    return s;
  }

  void init() {
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,          OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 0,                    OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context) throw std::runtime_error("Renderer: OSMesa cannot create a GL 3.3 context");
    color_buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
    makeCurrent();
    gl.load();

    GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = gl.glCreateProgram();
    gl.glAttachShader(program, vs);
    gl.glAttachShader(program, fs);
    gl.glBindAttribLocation(program, kPosition, "a_position");
    gl.glBindAttribLocation(program, kUv, "a_uv");
    gl.glBindAttribLocation(program, kColor, "a_color");
    gl.glBindAttribLocation(program, kLight, "a_light");
    gl.glBindFragDataLocation(program, 0, "o_color");
    gl.glLinkProgram(program);
    gl.glDeleteShader(vs);
    gl.glDeleteShader(fs);
    GLint ok = 0;
    gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048];
      gl.glGetProgramInfoLog(program, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("Renderer: shader does not link: ") + log);
    }
    u_mvp = gl.glGetUniformLocation(program, "u_mvp");
    u_texture = gl.glGetUniformLocation(program, "u_texture");
    u_textured = gl.glGetUniformLocation(program, "u_textured");
    gl.glUseProgram(program);
    gl.glUniform1i(u_texture, 0);

    gl.glGenVertexArrays(1, &vao);
    gl.glGenBuffers(1, &vbo);
    gl.glBindVertexArray(vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto attrib = [&](GLuint index, GLint size, std::size_t offset) {
      gl.glEnableVertexAttribArray(index);
      gl.glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                               reinterpret_cast<const void*>(offset));
    };
    attrib(kPosition, 3, offsetof(Vertex, position));
    attrib(kUv, 2, offsetof(Vertex, uv));
    attrib(kColor, 3, offsetof(Vertex, color));
    attrib(kLight, 3, offsetof(Vertex, light));

    gl.glGenSamplers(1, &sampler_repeat);
    gl.glGenSamplers(1, &sampler_clamp);
    for (GLuint s : {sampler_repeat, sampler_clamp}) {
      const GLint wrap = s == sampler_repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
      gl.glSamplerParameteri(s, GL_TEXTURE_WRAP_S, wrap);
      gl.glSamplerParameteri(s, GL_TEXTURE_WRAP_T, wrap);
      gl.glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      gl.glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    gl.glActiveTexture(GL_TEXTURE0);

    gl.glViewport(0, 0, width, height);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glClearDepth(1.0);
    // The projection maps image rows downwards onto window y, which mirrors the screen:
    // faces wound counter-clockwise about their outward normal come out clockwise.
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    gl.glFrontFace(GL_CW);
    gl.glDisable(GL_DITHER);
    gl.glDisable(GL_BLEND);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (GLenum e = gl.glGetError()) throw std::runtime_error("Renderer: GL error " + std::to_string(e));
  }

  void releaseScene() {
    if (!textures.empty()) gl.glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    textures.clear();
    batches.clear();
    box_count = vertex_count = 0;
  }

  ~Impl() {
    if (!context) return;
    if (OSMesaGetCurrentContext() == context ||
        OSMesaMakeCurrent(context, color_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      if (gl.glDeleteTextures) {
        releaseScene();
        gl.glDeleteSamplers(1, &sampler_repeat);
        gl.glDeleteSamplers(1, &sampler_clamp);
        gl.glDeleteBuffers(1, &vbo);
        gl.glDeleteVertexArrays(1, &vao);
        gl.glDeleteProgram(program);
      }
    }
    OSMesaDestroyContext(context);
  }
};

namespace {

// The six faces of a box as 36 vertices (two triangles each, counter-clockwise about the
// outward normal), with texture coordinates per the conventions of renderer.h.
void appendBox(const SceneBox& box, const Scene& scene, int texture_cols, int texture_rows,
               std::vector<Vertex>& out) {
  const Eigen::Matrix3d axes = box.pose.linear();
  const Eigen::Vector3d centre = box.pose.translation();
  const Eigen::Vector3d half = 0.5 * box.size.cwiseAbs();
  const Eigen::Vector3d to_sun = -scene.sun_direction.normalized();
  for (int k = 0; k < 3; ++k) {
    for (int sign : {1, -1}) {
      const Eigen::Vector3d normal = sign * axes.col(k);
      // "Up" on the face: the in-plane box axis (either sign) closest to world +z; the tiny
      // terms break ties on horizontal faces (towards +y, then +x).
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      int up_axis = i;
      double up_sign = 1.0, best = -1e300;
      for (int a : {i, j}) {
        for (double s : {1.0, -1.0}) {
          const Eigen::Vector3d d = s * axes.col(a);
          const double score = d.z() + 1e-3 * d.y() + 1e-6 * d.x();
          if (score > best) best = score, up_axis = a, up_sign = s;
        }
      }
      const int right_axis = up_axis == i ? j : i;
      const Eigen::Vector3d up = up_sign * axes.col(up_axis);
      const Eigen::Vector3d right = up.cross(normal);  // seen from outside: to the right
      const double w = 2.0 * half(right_axis), h = 2.0 * half(up_axis);
      const Eigen::Vector3d face_centre = centre + normal * half(k);

      // Texture coordinates: s = 0 at the left edge, t = 0 at the texture's top row.
      double s_len = w, t_len = h;  // metres per repeat
      if (box.texture_tile > 0.0) {
        s_len = box.texture_tile;
        t_len = box.texture_tile * (texture_cols > 0 ? double(texture_rows) / texture_cols : 1.0);
      }
      const double light_scale = std::max(0.0, normal.dot(to_sun));
      Vertex corner[4];  // bottom-left, bottom-right, top-right, top-left
      const double rs[4] = {-0.5, 0.5, 0.5, -0.5}, us[4] = {-0.5, -0.5, 0.5, 0.5};
      for (int c = 0; c < 4; ++c) {
        const double r = rs[c] * w, u = us[c] * h;
        const Eigen::Vector3d p = face_centre + r * right + u * up;
        Vertex& v = corner[c];
        for (int d = 0; d < 3; ++d) {
          v.position[d] = static_cast<float>(p(d));
          v.color[d] = std::clamp(box.color(d), 0.f, 1.f);
          v.light[d] = static_cast<float>(scene.ambient(d) + scene.sun_color(d) * light_scale);
        }
        v.uv[0] = static_cast<float>((r + 0.5 * w) / s_len);
        v.uv[1] = static_cast<float>(1.0 - (u + 0.5 * h) / t_len);
      }
      for (int c : {0, 1, 2, 0, 2, 3}) out.push_back(corner[c]);
    }
  }
}

}  // namespace

Renderer::Renderer(int width, int height) : impl_(new Impl) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("Renderer: non-positive size");
  impl_->width = width;
  impl_->height = height;
  impl_->init();
}

Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
std::size_t Renderer::boxCount() const { return impl_->box_count; }
std::size_t Renderer::triangleCount() const { return impl_->vertex_count / 3; }

void Renderer::setScene(const Scene& scene) {
  Impl& m = *impl_;
  m.makeCurrent();
  Gl& gl = m.gl;
  m.releaseScene();

  // One texture object per distinct file, in order of first use.
  struct Texture {
    GLuint id;
    int cols, rows;
  };
  std::map<std::string, Texture> by_path;
  for (const SceneBox& box : scene.boxes) {
    if (box.texture.empty() || by_path.count(box.texture)) continue;
    const cv::Mat rgba = loadRgba(box.texture);
    if (rgba.empty())
      throw std::runtime_error("Renderer: box '" + box.name + "': cannot read texture '" +
                               box.texture + "' as an 8/16-bit grey, RGB or RGBA image");
    GLuint id = 0;
    gl.glGenTextures(1, &id);
    m.textures.push_back(id);
    gl.glBindTexture(GL_TEXTURE_2D, id);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, rgba.cols, rgba.rows, 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, rgba.data);
    gl.glGenerateMipmap(GL_TEXTURE_2D);
    by_path[box.texture] = {id, rgba.cols, rgba.rows};
  }
  gl.glBindTexture(GL_TEXTURE_2D, 0);

  // Vertices grouped by (texture, wrap mode): plain boxes first, then textures in order of
  // first use.
  std::vector<std::pair<std::pair<GLuint, bool>, std::vector<Vertex>>> groups;
  const auto groupOf = [&](GLuint texture, bool repeat) -> std::vector<Vertex>& {
    for (auto& g : groups)
      if (g.first == std::make_pair(texture, repeat)) return g.second;
    groups.push_back({{texture, repeat}, {}});
    return groups.back().second;
  };
  groupOf(0, false);
  for (const SceneBox& box : scene.boxes) {
    if (box.texture.empty()) {
      appendBox(box, scene, 0, 0, groupOf(0, false));
    } else {
      const Texture& t = by_path.at(box.texture);
      appendBox(box, scene, t.cols, t.rows, groupOf(t.id, box.texture_tile > 0.0));
    }
  }
  std::vector<Vertex> all;
  for (auto& g : groups) {
    if (g.second.empty()) continue;
    m.batches.push_back({g.first.first, g.first.second, static_cast<GLint>(all.size()),
                         static_cast<GLsizei>(g.second.size())});
    all.insert(all.end(), g.second.begin(), g.second.end());
  }
  gl.glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, all.size() * sizeof(Vertex), all.data(), GL_STATIC_DRAW);
  m.box_count = scene.boxes.size();
  m.vertex_count = all.size();
  for (int d = 0; d < 3; ++d) m.clear_color[d] = static_cast<float>(srgbEncode(scene.sky_color(d)));
  if (GLenum e = gl.glGetError())
    throw std::runtime_error("Renderer: GL error " + std::to_string(e) + " in setScene");
}

void Renderer::render(const Eigen::Isometry3d& optical_frame_in_world, const PinholeCamera& camera,
                      uint8_t* rgb_out) {
  Impl& m = *impl_;
  if (camera.width != m.width || camera.height != m.height)
    throw std::invalid_argument("Renderer::render: camera size differs from the renderer's");
  if (!(camera.fx > 0 && camera.fy > 0 && camera.near > 0 && camera.far > camera.near))
    throw std::invalid_argument("Renderer::render: needs fx, fy > 0 and 0 < near < far");
  m.makeCurrent();
  Gl& gl = m.gl;
  const Eigen::Matrix4f mvp =
      (glProjection(camera) * optical_frame_in_world.inverse(Eigen::Isometry).matrix()).cast<float>();
  gl.glClearColor(m.clear_color[0], m.clear_color[1], m.clear_color[2], 1.f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glUseProgram(m.program);
  gl.glUniformMatrix4fv(m.u_mvp, 1, GL_FALSE, mvp.data());
  gl.glBindVertexArray(m.vao);
  for (const Impl::Batch& b : m.batches) {
    gl.glUniform1i(m.u_textured, b.texture != 0);
    gl.glBindTexture(GL_TEXTURE_2D, b.texture);
    gl.glBindSampler(0, b.repeat ? m.sampler_repeat : m.sampler_clamp);
    gl.glDrawArrays(GL_TRIANGLES, b.first, b.count);
  }
  // GL's row 0 is the image's top row (see glProjection).
  gl.glReadPixels(0, 0, m.width, m.height, GL_RGB, GL_UNSIGNED_BYTE, rgb_out);
}

}  // namespace ode_humanoid_sim
