// OSMesa backend of the renderer: an OpenGL 4.5 core-profile context on llvmpipe rendering
// into a multisampled framebuffer object, resolved into the context's own buffer and read
// back top row first. GL entry points come straight from libOSMesa (GL_GLEXT_PROTOTYPES).

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <tuple>

#include "core/error.h"
#include "render/camera.h"

namespace graspsim::render {
namespace {

// ---------------------------------------------------------------------------------------------
// Shaders: one program for everything, lit per vertex (Gouraud) because llvmpipe's cost is
// per fragment: a key light from above and a headlight along the view direction, both sides
// of every surface lit (the fragment picks the side facing the camera). Mode 0: lit; mode 1:
// lit checkered floor (0.5 m squares); mode 2: unlit (lines).

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform vec4 u_colour;
uniform vec3 u_view_dir;
uniform int u_mode;
out vec4 v_front;
out vec4 v_back;
out vec2 v_xy_w;
float shade(vec3 n) {
  const vec3 key = normalize(vec3(-0.35, -0.55, 0.76));
  return 0.30 + 0.50 * max(dot(n, key), 0.0) + 0.30 * max(dot(n, -u_view_dir), 0.0);
}
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  vec4 base = u_colour * a_colour;
  if (u_mode == 2) {
    v_front = base;
    v_back = base;
  } else {
    vec3 n = normalize(u_normal_matrix * a_normal);
    v_front = vec4(min(base.rgb * shade(n), vec3(1.0)), base.a);
    v_back = vec4(min(base.rgb * shade(-n), vec3(1.0)), base.a);
  }
  v_xy_w = p.xy;
  gl_Position = u_view_proj * p;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec4 v_front;
in vec4 v_back;
in vec2 v_xy_w;
uniform int u_mode;
out vec4 frag;
void main() {
  frag = gl_FrontFacing ? v_front : v_back;
  if (u_mode == 1) frag.rgb *= mix(0.88, 1.0, mod(floor(v_xy_w.x * 2.0) + floor(v_xy_w.y * 2.0), 2.0));
}
)";

GLuint compileShader(GLenum kind, const char* src) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error("OSMesa", std::string("shader does not compile: ") + log);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Geometry preparation: unindexed triangles with normals smoothed across edges flatter than
// the crease angle (cylinders and spheres look round, boxes keep their edges).

constexpr double kCreaseCos = 0.766;  // cos 40°

std::vector<float> smoothTriangles(const TriangleMesh& m) {
  const int nt = static_cast<int>(m.triangles.size());
  std::vector<Eigen::Vector3d> fn(nt), fu(nt);  // area-weighted and unit face normals
  std::vector<std::vector<int>> incident(m.vertices.size());
  for (int t = 0; t < nt; ++t) {
    const auto& tri = m.triangles[t];
    fn[t] = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
    const double len = fn[t].norm();
    fu[t] = len > 0 ? Eigen::Vector3d(fn[t] / len) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) incident[tri[k]].push_back(t);
  }
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(nt) * 18);
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles[t][k];
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int u : incident[v])
        if (fu[u].dot(fu[t]) > kCreaseCos) n += fn[u];
      if (n.norm() < 1e-20) n = fu[t].norm() > 0 ? fu[t] : Eigen::Vector3d::UnitZ();
      n.normalize();
      const Eigen::Vector3d& p = m.vertices[v];
      out.insert(out.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
    }
  }
  return out;
}

// What identifies a shape's geometry: primitives by type and dimensions, meshes by object.
using MeshKey = std::tuple<int, double, double, double, double, double, const void*>;

MeshKey keyOf(const Shape& s) {
  switch (s.type) {
    case Shape::Type::Box: return {0, s.size.x(), s.size.y(), s.size.z(), 0, 0, nullptr};
    case Shape::Type::Cylinder: return {1, s.radius, s.length, 0, 0, 0, nullptr};
    case Shape::Type::Sphere: return {2, s.radius, 0, 0, 0, 0, nullptr};
    case Shape::Type::Mesh: return {3, 0, 0, 0, 0, 0, s.mesh.get()};
  }
  return {};
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei vertex_count = 0;
  std::shared_ptr<const TriangleMesh> keep_alive;  // a mesh key is its address: hold it
  long last_used = 0;
  Eigen::Vector3d centre_S = Eigen::Vector3d::Zero();  // for sorting translucent solids
};

Eigen::Matrix4f toGl(const Eigen::Isometry3d& X) { return X.matrix().cast<float>(); }

}  // namespace

Eigen::Vector3i backgroundBytes(const RenderOptions& o) {
  Eigen::Vector3i b;
  for (int i = 0; i < 3; ++i) b[i] = static_cast<int>(std::lround(std::clamp(o.background[i], 0.0, 1.0) * 255.0));
  return b;
}

// ---------------------------------------------------------------------------------------------

struct Renderer::Impl {
  RenderOptions options;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;  // the context's colour buffer (bottom row first)
  int width = 0, height = 0;
  GLuint program = 0;
  GLint u_model = -1, u_normal_matrix = -1, u_view_proj = -1, u_colour = -1, u_view_dir = -1, u_mode = -1;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  int samples = 0;  // in use (0: draw straight into the context's buffer)
  GLuint stream_vao = 0, stream_vbo = 0;  // per-frame lines and coloured patches
  GLuint floor_vao = 0, floor_vbo = 0;
  std::map<MeshKey, GpuMesh> meshes;
  long frame = 0;
  float line_width_max = 1.0f;

  explicit Impl(const RenderOptions& o) : options(o) {
    // Mesa crashes inside context creation for an unavailable GALLIUM_DRIVER: refuse first.
    if (const char* drv = std::getenv("GALLIUM_DRIVER")) {
      const std::string d = drv;
      if (!d.empty() && d != "llvmpipe" && d != "softpipe")
        throw Error("OSMesa", "GALLIUM_DRIVER=" + d + " is not available for off-screen rendering (use llvmpipe or softpipe, or unset it)");
    }
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, o.gl_major, OSMESA_CONTEXT_MINOR_VERSION, o.gl_minor, 0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx)
      throw Error("OSMesa", "cannot create an OpenGL " + std::to_string(o.gl_major) + "." + std::to_string(o.gl_minor) +
                                " core-profile context (OSMesaCreateContextAttribs returned NULL)");
    makeCurrent(16, 16);
    setUpPipeline();
  }

  ~Impl() {
    if (ctx) OSMesaDestroyContext(ctx);  // frees every GL object of the context
  }

  void makeCurrent(int w, int h) {
    if (w != width || h != height || buffer.empty()) {
      buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
      width = w;
      height = h;
    }
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
      throw Error("OSMesa", "cannot make the context current at " + std::to_string(w) + "x" + std::to_string(h));
  }

  void setUpPipeline() {
    // Program and uniforms.
    const GLuint vs = compileShader(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compileShader(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = "";
      glGetProgramInfoLog(program, sizeof log, nullptr, log);
      throw Error("OSMesa", std::string("shader program does not link: ") + log);
    }
    glDeleteShader(vs);
    glDeleteShader(fs);
    u_model = glGetUniformLocation(program, "u_model");
    u_normal_matrix = glGetUniformLocation(program, "u_normal_matrix");
    u_view_proj = glGetUniformLocation(program, "u_view_proj");
    u_colour = glGetUniformLocation(program, "u_colour");
    u_view_dir = glGetUniformLocation(program, "u_view_dir");
    u_mode = glGetUniformLocation(program, "u_mode");

    // Streaming buffer: position, normal, colour (10 floats a vertex).
    glGenVertexArrays(1, &stream_vao);
    glGenBuffers(1, &stream_vbo);
    glBindVertexArray(stream_vao);
    glBindBuffer(GL_ARRAY_BUFFER, stream_vbo);
    for (int a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(6 * sizeof(float)));

    // Floor: one quad at z = 0, normal +z.
    const float e = static_cast<float>(options.floor_half_extent_m);
    const float quad[] = {-e, -e, 0, 0, 0, 1, e, -e, 0, 0, 0, 1, e, e, 0, 0, 0, 1,
                          -e, -e, 0, 0, 0, 1, e, e, 0, 0, 0, 1, -e, e, 0, 0, 0, 1};
    glGenVertexArrays(1, &floor_vao);
    glGenBuffers(1, &floor_vbo);
    glBindVertexArray(floor_vao);
    glBindBuffer(GL_ARRAY_BUFFER, floor_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);

    GLfloat range[2] = {1, 1};
    glGetFloatv(options.samples > 1 ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
    line_width_max = std::max(1.0f, range[1]);
  }

  // The multisampled target at the current size (recreated when the size changes).
  void prepareTarget() {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int want = options.samples > 1 ? std::min(options.samples, static_cast<int>(max_samples)) : 0;
    GLint fb_w = -1, fb_h = -1;
    if (fbo) {
      glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &fb_w);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &fb_h);
    }
    if (want <= 1) {
      samples = 0;
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return;
    }
    if (!fbo || fb_w != width || fb_h != height || samples != want) {
      if (fbo) {
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour_rb);
        glDeleteRenderbuffers(1, &depth_rb);
      }
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &colour_rb);
      glGenRenderbuffers(1, &depth_rb);
      glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, want, GL_RGBA8, width, height);
      glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, want, GL_DEPTH_COMPONENT24, width, height);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("OSMesa", "multisampled framebuffer is incomplete (" + std::to_string(want) + " samples)");
      samples = want;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  }

  GpuMesh& meshFor(const Shape& shape) {
    const MeshKey key = keyOf(shape);
    auto it = meshes.find(key);
    if (it == meshes.end()) {
      if (shape.type == Shape::Type::Mesh && (!shape.mesh || shape.mesh->empty()))
        throw Error("render", "a mesh shape has no triangles" + (shape.source.empty() ? "" : " (" + shape.source + ")"));
      const TriangleMesh m = shape.toMesh(32);
      const std::vector<float> data = smoothTriangles(m);
      GpuMesh g;
      g.vertex_count = static_cast<GLsizei>(data.size() / 6);
      g.centre_S = m.bounds().center();
      if (shape.type == Shape::Type::Mesh) g.keep_alive = shape.mesh;
      glGenVertexArrays(1, &g.vao);
      glGenBuffers(1, &g.vbo);
      glBindVertexArray(g.vao);
      glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
      glEnableVertexAttribArray(0);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
      glBindVertexArray(0);
      it = meshes.emplace(key, std::move(g)).first;
    }
    it->second.last_used = frame;
    return it->second;
  }

  // Drops geometry no frame has used for a while (overlay meshes rebuilt per frame, say).
  void evictStale() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (frame - it->second.last_used > 16) {
        glDeleteBuffers(1, &it->second.vbo);
        glDeleteVertexArrays(1, &it->second.vao);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  void drawSolid(const Solid& s, GpuMesh& g) {
    const Eigen::Matrix4f model = toGl(s.X_WS);
    const Eigen::Matrix3f normal = s.X_WS.linear().inverse().transpose().cast<float>();
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, normal.data());
    glUniform4f(u_colour, float(s.rgba[0]), float(s.rgba[1]), float(s.rgba[2]), float(s.rgba[3]));
    glBindVertexArray(g.vao);
    glVertexAttrib4f(2, 1, 1, 1, 1);  // no per-vertex colour: white
    glDrawArrays(GL_TRIANGLES, 0, g.vertex_count);
  }

  void drawStream(const std::vector<float>& data, GLenum mode) {
    if (data.empty()) return;
    glBindVertexArray(stream_vao);
    glBindBuffer(GL_ARRAY_BUFFER, stream_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glDrawArrays(mode, 0, static_cast<GLsizei>(data.size() / 10));
  }

  Image render(const DrawList& list, const Camera& camera, const Overlays& overlays) {
    validateCamera(camera, "camera '" + camera.name + "'");
    ++frame;
    makeCurrent(camera.width, camera.height);
    prepareTarget();

    // Frame set-up: viewport, clear, depth test, camera matrices.
    glViewport(0, 0, width, height);
    const Eigen::Vector3i bg = backgroundBytes(options);
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
    glDepthMask(GL_TRUE);  // glClear honours the depth mask
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    if (samples) glEnable(GL_MULTISAMPLE);
    glUseProgram(program);
    const Eigen::Isometry3d X_CW = viewTransform(camera);
    const Eigen::Matrix4f view_proj =
        (projectionMatrix(camera, options.near_m, options.far_m) * X_CW.matrix()).cast<float>();
    glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, view_proj.data());
    const Eigen::Vector3d view_dir = (camera.target - camera.position).normalized();
    glUniform3f(u_view_dir, float(view_dir.x()), float(view_dir.y()), float(view_dir.z()));
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    const Eigen::Matrix3f identity3 = Eigen::Matrix3f::Identity();

    // Opaque solids (scene, then overlay markers) near to far, so that llvmpipe's early depth
    // test skips hidden fragments; translucent ones are collected for later.
    glUniform1i(u_mode, 0);
    struct Translucent {
      double depth;  // z of the centre in the camera frame (more negative: farther)
      const Solid* solid;
      int patch;
    };
    struct Opaque {
      double depth;
      const Solid* solid;
      GpuMesh* mesh;
    };
    std::vector<Translucent> translucent;
    std::vector<Opaque> opaque;
    auto sortSolid = [&](const Solid& s) {
      GpuMesh& g = meshFor(s.shape);
      const double z = (X_CW * (s.X_WS * g.centre_S)).z();
      if (s.rgba[3] < 1.0)
        translucent.push_back({z, &s, -1});
      else
        opaque.push_back({z, &s, &g});
    };
    for (const Solid& s : list.solids) sortSolid(s);
    for (const Solid& s : overlays.solids) sortSolid(s);
    std::stable_sort(opaque.begin(), opaque.end(), [](const Opaque& a, const Opaque& b) { return a.depth > b.depth; });
    for (const Opaque& o : opaque) drawSolid(*o.solid, *o.mesh);

    // Floor, after the solids (mostly hidden behind them), slightly below z = 0 so that bodies
    // standing on it win the depth test.
    if (options.floor) {
      Eigen::Matrix4f m = identity;
      m(2, 3) = -5e-4f;
      glUniform1i(u_mode, 1);
      glUniformMatrix4fv(u_model, 1, GL_FALSE, m.data());
      glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, identity3.data());
      glUniform4f(u_colour, 0.78f, 0.78f, 0.76f, 1.0f);
      glBindVertexArray(floor_vao);
      glVertexAttrib4f(2, 1, 1, 1, 1);
      glDrawArrays(GL_TRIANGLES, 0, 6);
      glUniform1i(u_mode, 0);
    }

    // Coloured patches: opaque triangles now, translucent ones with the translucent solids.
    std::vector<float> opaque_tris;
    for (std::size_t p = 0; p < overlays.patches.size(); ++p) {
      const ColouredTriangles& ct = overlays.patches[p];
      if (ct.vertices.size() != 3 * ct.colours.size())
        throw Error("render", "coloured triangles need 3 vertices per colour, got " + std::to_string(ct.vertices.size()) +
                                  " vertices for " + std::to_string(ct.colours.size()) + " colours");
      bool any_clear = false;
      for (std::size_t t = 0; t < ct.colours.size(); ++t) {
        const Eigen::Vector4d& c = ct.colours[t];
        if (c[3] < 1.0) {
          any_clear = true;
          continue;
        }
        appendTriangle(opaque_tris, ct, t);
      }
      if (any_clear) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto& v : ct.vertices) centre += v;
        centre /= std::max<std::size_t>(1, ct.vertices.size());
        translucent.push_back({(X_CW * centre).z(), nullptr, static_cast<int>(p)});
      }
    }
    glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.data());
    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, identity3.data());
    glUniform4f(u_colour, 1, 1, 1, 1);
    drawStream(opaque_tris, GL_TRIANGLES);

    // Lines, unlit, depth-tested.
    glUniform1i(u_mode, 2);
    for (const LineSet& ls : overlays.lines) {
      if (ls.segments.empty()) continue;
      std::vector<float> data;
      data.reserve(ls.segments.size() * 20);
      for (const auto& [a, b] : ls.segments)
        for (const Eigen::Vector3d* p : {&a, &b})
          data.insert(data.end(), {float(p->x()), float(p->y()), float(p->z()), 0, 0, 1, 1, 1, 1, 1});
      glUniform4f(u_colour, float(ls.rgba[0]), float(ls.rgba[1]), float(ls.rgba[2]), float(ls.rgba[3]));
      glLineWidth(std::clamp(static_cast<float>(ls.width_px), 1.0f, line_width_max));
      if (ls.rgba[3] < 1.0) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      }
      drawStream(data, GL_LINES);
      glDisable(GL_BLEND);
    }
    glLineWidth(1.0f);

    // Translucent solids and patches, far to near, blended, depth-tested but not written.
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const Translucent& a, const Translucent& b) { return a.depth < b.depth; });
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1i(u_mode, 0);
    for (const Translucent& t : translucent) {
      if (t.solid) {
        drawSolid(*t.solid, meshFor(t.solid->shape));
      } else {
        // The patch's translucent triangles, far to near too (a sphere's back before its front).
        const ColouredTriangles& ct = overlays.patches[t.patch];
        std::vector<std::pair<double, std::size_t>> order;
        for (std::size_t k = 0; k < ct.colours.size(); ++k)
          if (ct.colours[k][3] < 1.0)
            order.emplace_back((X_CW * ((ct.vertices[3 * k] + ct.vertices[3 * k + 1] + ct.vertices[3 * k + 2]) / 3.0)).z(), k);
        std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<float> tris;
        for (const auto& [depth, k] : order) appendTriangle(tris, ct, k);
        glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.data());
        glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, identity3.data());
        glUniform4f(u_colour, 1, 1, 1, 1);
        drawStream(tris, GL_TRIANGLES);
      }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);

    // Resolve the samples into the context's buffer and read it back, top row first.
    if (samples) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    Image img(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " while rendering");
    flipRows(img);
    evictStale();
    return img;
  }

  static void appendTriangle(std::vector<float>& out, const ColouredTriangles& ct, std::size_t t) {
    const Eigen::Vector3d& a = ct.vertices[3 * t];
    const Eigen::Vector3d& b = ct.vertices[3 * t + 1];
    const Eigen::Vector3d& c = ct.vertices[3 * t + 2];
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector4d& col = ct.colours[t];
    for (const Eigen::Vector3d* p : {&a, &b, &c})
      out.insert(out.end(), {float(p->x()), float(p->y()), float(p->z()), float(n.x()), float(n.y()), float(n.z()),
                             float(col[0]), float(col[1]), float(col[2]), float(col[3])});
  }

  static void flipRows(Image& img) {
    const std::size_t row = 4 * static_cast<std::size_t>(img.width);
    for (int y = 0; y < img.height / 2; ++y)
      std::swap_ranges(img.rgba.begin() + row * y, img.rgba.begin() + row * (y + 1),
                       img.rgba.begin() + row * (img.height - 1 - y));
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const DrawList& list, const Camera& camera, const Overlays& overlays) {
  return impl_->render(list, camera, overlays);
}

Image Renderer::renderFrame(const Scene& scene, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO,
                            const Camera& camera, const Overlays& overlays, const SceneStyle& style) {
  return impl_->render(describeScene(scene, q, X_WO, style), camera, overlays);  // render() validates the camera
}

const RenderOptions& Renderer::options() const { return impl_->options; }

std::string Renderer::glVersion() const {
  impl_->makeCurrent(impl_->width, impl_->height);
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

std::string Renderer::glRenderer() const {
  impl_->makeCurrent(impl_->width, impl_->height);
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

int Renderer::cachedMeshes() const { return static_cast<int>(impl_->meshes.size()); }

}  // namespace graspsim::render
