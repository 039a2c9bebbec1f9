#include "sim/render/snapshot.h"

#define GL_GLEXT_PROTOTYPES 1  // glBlendFuncSeparate (OpenGL 1.4), exported by libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <mutex>
#include <numbers>

namespace vantage::sim {

Camera OverviewCamera(const WorldGeometry& geometry) {
  Eigen::Vector3d robot_W = Eigen::Vector3d::Zero();
  int robot_bodies = 0;
  for (const BodyGeometry& body : geometry.bodies) {
    if (body.kind != BodyKind::kRobot) continue;
    robot_W += body.X_WB.translation();
    ++robot_bodies;
  }
  double azimuth = -0.25 * std::numbers::pi;
  if (robot_bodies > 0 && std::hypot(robot_W.x(), robot_W.y()) > 1e-6) {
    azimuth = std::atan2(robot_W.y(), robot_W.x()) - 70.0 * std::numbers::pi / 180.0;
  }
  Camera camera;
  constexpr double kDistance = 2.7;
  camera.eye_W = Eigen::Vector3d(kDistance * std::cos(azimuth), kDistance * std::sin(azimuth), 2.3);
  camera.target_W = Eigen::Vector3d(0.0, 0.0, 0.65);
  camera.fov_y_rad = 0.62;
  return camera;
}

Camera RobotCamera(const Eigen::Isometry3d& X_WL, const Eigen::Vector3d& target_W) {
  Camera camera;
  camera.eye_W = X_WL.translation();
  camera.target_W = target_W;
  camera.fov_y_rad = 0.9;
  camera.near_m = 0.15;
  return camera;
}

std::array<float, 4> ClassColour(std::string_view class_name) {
  // Distinct, saturated colours that stay clear of the point colours (yellow, grey) and of the
  // table's wood.
  static constexpr std::array<std::array<float, 3>, 10> kPalette{{{0.12F, 0.47F, 0.71F},
                                                                  {0.84F, 0.15F, 0.16F},
                                                                  {0.17F, 0.63F, 0.17F},
                                                                  {0.58F, 0.40F, 0.74F},
                                                                  {0.09F, 0.75F, 0.81F},
                                                                  {0.89F, 0.47F, 0.76F},
                                                                  {1.00F, 0.50F, 0.05F},
                                                                  {0.35F, 0.35F, 0.80F},
                                                                  {0.55F, 0.80F, 0.25F},
                                                                  {0.70F, 0.20F, 0.45F}}};
  std::uint32_t hash = 2166136261U;  // FNV-1a
  for (char c : class_name) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 16777619U;
  }
  const auto& c = kPalette[hash % kPalette.size()];
  return {c[0], c[1], c[2], 1.0F};
}

std::array<float, 4> BodyColour(const BodyGeometry& body) {
  if (body.kind == BodyKind::kObject) return ClassColour(body.class_name);
  return body.rgba;
}

std::array<float, 4> ProbabilityColour(double p_rel) {
  const float t = static_cast<float>(std::clamp(p_rel, 0.0, 1.0));
  // blue → green → red
  const float r = std::clamp(2.0F * t - 1.0F, 0.0F, 1.0F);
  const float b = std::clamp(1.0F - 2.0F * t, 0.0F, 1.0F);
  const float g = 1.0F - r - b;
  return {r, g, b, 0.35F};
}

namespace {

// Column-major 4×4 matrices for glLoadMatrixd.
Eigen::Matrix4d LookAt(const Camera& camera) {
  const Eigen::Vector3d f = (camera.target_W - camera.eye_W).normalized();
  Eigen::Vector3d s = f.cross(camera.up_W);
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(camera.eye_W);
  view(1, 3) = -u.dot(camera.eye_W);
  view(2, 3) = f.dot(camera.eye_W);
  return view;
}

Eigen::Matrix4d Perspective(const Camera& camera, double aspect) {
  const double f = 1.0 / std::tan(0.5 * camera.fov_y_rad);
  const double n = camera.near_m, fa = camera.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2.0 * fa * n / (n - fa);
  p(3, 2) = -1.0;
  return p;
}

// Flat-shaded triangles: three vertices and the face normal per triangle, in W.
struct TriangleBatch {
  std::vector<float> positions;
  std::vector<float> normals;

  void Add(const TriangleMesh& mesh, const Eigen::Isometry3d& X_WM) {
    for (const auto& tri : mesh.triangles) {
      const Eigen::Vector3d a = X_WM * mesh.vertices_M[tri[0]];
      const Eigen::Vector3d b = X_WM * mesh.vertices_M[tri[1]];
      const Eigen::Vector3d c = X_WM * mesh.vertices_M[tri[2]];
      Eigen::Vector3d n = (b - a).cross(c - a);
      const double norm = n.norm();
      if (norm <= 0.0) continue;
      n /= norm;
      for (const Eigen::Vector3d* v : {&a, &b, &c}) {
        for (int k = 0; k < 3; ++k) {
          positions.push_back(static_cast<float>((*v)[k]));
          normals.push_back(static_cast<float>(n[k]));
        }
      }
    }
  }

  void Draw() const {
    if (positions.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(positions.size() / 3));
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
};

// Points of one size in pixels, unlit, with a colour each, drawn from arrays as GL_POINTS.
class PointBatch {
 public:
  void Add(const Eigen::Vector3d& p_W, const std::array<float, 3>& rgb, float alpha = 1.0F) {
    positions_.insert(positions_.end(), {static_cast<float>(p_W.x()), static_cast<float>(p_W.y()),
                                         static_cast<float>(p_W.z())});
    colours_.insert(colours_.end(), {rgb[0], rgb[1], rgb[2], alpha});
  }

  void Draw(float size_px) const {
    if (positions_.empty()) return;
    glPointSize(size_px);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions_.data());
    glColorPointer(4, GL_FLOAT, 0, colours_.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(positions_.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  std::vector<float> positions_;
  std::vector<float> colours_;
};

void Vertex(const Eigen::Vector3d& p) { glVertex3d(p.x(), p.y(), p.z()); }

// A circle of radius r about `axis` through `center`, as a line loop.
void Circle(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double r,
            int segments = 48) {
  const Eigen::Vector3d a = axis.normalized();
  Eigen::Vector3d e1 = a.unitOrthogonal();
  const Eigen::Vector3d e2 = a.cross(e1);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < segments; ++i) {
    const double t = 2.0 * std::numbers::pi * i / segments;
    Vertex(center + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  glEnd();
}

void DrawPrimitive(const planner::ObstaclePrimitive& primitive) {
  using Kind = planner::ObstaclePrimitive::Kind;
  if (primitive.kind == Kind::kBox) {
    const Eigen::Vector3d& h = primitive.half_extents_m;
    glBegin(GL_LINES);
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int su = -1; su <= 1; su += 2) {
        for (int sv = -1; sv <= 1; sv += 2) {
          Eigen::Vector3d p0, p1;
          p0[axis] = -h[axis];
          p1[axis] = h[axis];
          p0[u] = p1[u] = su * h[u];
          p0[v] = p1[v] = sv * h[v];
          Vertex(primitive.X_WB * p0);
          Vertex(primitive.X_WB * p1);
        }
      }
    }
    glEnd();
    return;
  }
  const Eigen::Vector3d c = primitive.center_W;
  const double r = primitive.radius_m;
  if (primitive.kind == Kind::kSphere) {
    // Horizontal circles of latitude within the slab, and meridian arcs.
    const double z_lo = std::max(c.z() - r, primitive.z_min_m);
    const double z_hi = std::min(c.z() + r, primitive.z_max_m);
    if (z_lo >= z_hi) return;
    constexpr int kRings = 8;
    for (int i = 0; i <= kRings; ++i) {
      const double z = z_lo + (z_hi - z_lo) * i / kRings;
      const double rr = std::sqrt(std::max(0.0, r * r - (z - c.z()) * (z - c.z())));
      Circle({c.x(), c.y(), z}, Eigen::Vector3d::UnitZ(), rr);
    }
    constexpr int kMeridians = 12;
    for (int m = 0; m < kMeridians; ++m) {
      const double az = 2.0 * std::numbers::pi * m / kMeridians;
      glBegin(GL_LINE_STRIP);
      for (int i = 0; i <= 24; ++i) {
        const double z = z_lo + (z_hi - z_lo) * i / 24;
        const double rr = std::sqrt(std::max(0.0, r * r - (z - c.z()) * (z - c.z())));
        Vertex({c.x() + rr * std::cos(az), c.y() + rr * std::sin(az), z});
      }
      glEnd();
    }
    return;
  }
  // Cylinder: the part of the infinite cylinder inside the slab z_min ≤ z ≤ z_max.
  const Eigen::Vector3d a = primitive.axis_W.normalized();
  double s0 = -0.5, s1 = 0.5;
  if (std::abs(a.z()) > 1e-6) {
    s0 = (primitive.z_min_m - c.z()) / a.z();
    s1 = (primitive.z_max_m - c.z()) / a.z();
    if (s0 > s1) std::swap(s0, s1);
  }
  Circle(c + s0 * a, a, r);
  Circle(c + s1 * a, a, r);
  const Eigen::Vector3d e1 = a.unitOrthogonal();
  const Eigen::Vector3d e2 = a.cross(e1);
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 12;
    const Eigen::Vector3d off = r * (std::cos(t) * e1 + std::sin(t) * e2);
    Vertex(c + s0 * a + off);
    Vertex(c + s1 * a + off);
  }
  glEnd();
}

// The laser points, rasterised on the CPU into the read-back frame: llvmpipe spends about a
// microsecond per GL point, a sweep has ~120k of them, and one pass over them here costs a few
// milliseconds. Each point is a 2×2 px square (GL's non-smooth point of size 2: the pixels whose
// centres lie within 1 px of the projected centre in x and y), unlit, depth-tested (≤) against
// the world's depth buffer and against the points drawn before it, in input order, as
// glDrawArrays(GL_POINTS) would. `rgb` and `depth` are in OpenGL's order (bottom row first).
void SplatPoints(const SnapshotOverlays& overlays, const Camera& camera,
                 const Eigen::Matrix4d& clip_from_W, int w, int h, std::vector<std::uint8_t>& rgb,
                 std::vector<float>& depth) {
  constexpr std::array<std::uint8_t, 3> kTarget{255, 219, 0};  // (1, 0.86, 0)
  constexpr std::array<std::uint8_t, 3> kOther{89, 89, 97};    // (0.35, 0.35, 0.38)
  for (std::size_t i = 0; i < overlays.points_W.size(); ++i) {
    const Eigen::Vector3d& p_W = overlays.points_W[i];
    // Nudged 1 cm towards the eye so that range noise does not bury points in their surface.
    const Eigen::Vector3d q_W = p_W + 0.01 * (camera.eye_W - p_W).normalized();
    const Eigen::Vector4d c = clip_from_W * q_W.homogeneous();
    if (!(c.w() > 0.0) || c.z() < -c.w() || c.z() > c.w()) continue;  // near/far clipping
    const double x = (c.x() / c.w() + 1.0) * 0.5 * w;
    const double y = (c.y() / c.w() + 1.0) * 0.5 * h;
    if (!(x > -2.0 && x < w + 2.0 && y > -2.0 && y < h + 2.0)) continue;
    const auto z = static_cast<float>((c.z() / c.w() + 1.0) * 0.5);
    const bool target = i < overlays.point_is_target.size() && overlays.point_is_target[i];
    const std::array<std::uint8_t, 3>& colour = target ? kTarget : kOther;
    const int x0 = static_cast<int>(std::floor(x - 0.5));
    const int y0 = static_cast<int>(std::floor(y - 0.5));
    for (int py = std::max(y0, 0); py <= std::min(y0 + 1, h - 1); ++py) {
      for (int px = std::max(x0, 0); px <= std::min(x0 + 1, w - 1); ++px) {
        const std::size_t k = static_cast<std::size_t>(py) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(px);
        if (!(z <= depth[k])) continue;
        depth[k] = z;
        std::copy(colour.begin(), colour.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * k));
      }
    }
  }
}

}  // namespace

SnapshotRenderer::SnapshotRenderer(int width_px, int height_px) : context_(width_px, height_px) {
  context_.MakeCurrent();
  renderer_name_ = context_.Renderer();
  static std::once_flag logged;
  std::call_once(logged,
                 [this] { std::cerr << "vantage: GL renderer: " << renderer_name_ << "\n"; });
}

Image SnapshotRenderer::Render(const WorldGeometry& geometry, const Camera& camera,
                               const SnapshotOverlays& overlays) {
  context_.MakeCurrent();
  const int w = context_.width_px(), h = context_.height_px();
  glViewport(0, 0, w, h);
  glClearColor(kBackgroundRgb[0] / 255.0F, kBackgroundRgb[1] / 255.0F, kBackgroundRgb[2] / 255.0F,
               1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d projection = Perspective(camera, static_cast<double>(w) / h);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = LookAt(camera);
  glLoadMatrixd(view.data());

  // One directional light from above and behind the camera, plus ambient; set after the view
  // matrix so that its direction is in W.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const Eigen::Vector3d light_W =
      (camera.eye_W - camera.target_W).normalized() + Eigen::Vector3d(0.3, 0.2, 1.5);
  const GLfloat light_dir[] = {static_cast<GLfloat>(light_W.x()), static_cast<GLfloat>(light_W.y()),
                               static_cast<GLfloat>(light_W.z()), 0.0F};
  const GLfloat diffuse[] = {0.75F, 0.75F, 0.75F, 1.0F};
  const GLfloat ambient[] = {0.35F, 0.35F, 0.35F, 1.0F};
  const GLfloat none[] = {0.0F, 0.0F, 0.0F, 1.0F};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_FLAT);

  // Opaque world, pushed back a little so that points on its surfaces stay visible.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0F, 4.0F);
  for (const BodyGeometry& body : geometry.bodies) {
    if (!body.mesh || body.mesh->empty()) continue;
    TriangleBatch batch;
    batch.Add(*body.mesh, body.X_WB);
    const std::array<float, 4> c = BodyColour(body);
    glColor4f(c[0], c[1], c[2], 1.0F);
    batch.Draw();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Sensor origins (few) and obstacle primitives in GL, unlit.
  glDisable(GL_LIGHTING);
  PointBatch origins;
  for (const Eigen::Vector3d& o : overlays.sensor_origins_W) origins.Add(o, {0.0F, 0.85F, 0.9F});
  origins.Draw(9.0F);
  if (!overlays.obstacles.empty()) {
    glLineWidth(1.5F);
    glColor3f(0.85F, 0.0F, 0.85F);
    for (const auto& primitive : overlays.obstacles) DrawPrimitive(primitive);
  }

  // Read back through GL (which waits for the rasteriser), then draw the laser points into the
  // frame on the CPU (SplatPoints).
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<std::uint8_t> rgb(pixels * 3U);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  if (!overlays.points_W.empty()) {
    std::vector<float> depth(pixels);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    SplatPoints(overlays, camera, projection * view, w, h, rgb, depth);
  }

  // Hypotheses last, translucent, depth-tested against the world without writing depth. They
  // are drawn over a cleared colour buffer (rgb 0, alpha 1) with the colour blended as usual and
  // the alpha multiplied by (1 - α) per layer, which leaves A = their blended colour and
  // B = Π(1 - α); the frame under them is then dst → A + B·dst, as if they had been blended
  // onto it directly.
  if (!overlays.hypotheses.empty()) {
    double p_max = 0.0;
    for (const auto& o : overlays.hypotheses) p_max = std::max(p_max, o.hypothesis.p);
    glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const auto& o : overlays.hypotheses) {
      const std::array<float, 4> c = ProbabilityColour(p_max > 0.0 ? o.hypothesis.p / p_max : 0.0);
      glColor4f(c[0], c[1], c[2], c[3]);
      if (o.mesh_O) {
        glEnable(GL_LIGHTING);
        TriangleBatch batch;
        batch.Add(*o.mesh_O, o.hypothesis.X_WO);
        batch.Draw();
        glDisable(GL_LIGHTING);
      } else {
        PointBatch cloud;
        for (const Eigen::Vector3d& p : o.hypothesis.cloud_W)
          cloud.Add(p, {c[0], c[1], c[2]}, c[3]);
        cloud.Draw(3.0F);
      }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    std::vector<std::uint8_t> layer(pixels * 4U);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, layer.data());
    for (std::size_t k = 0; k < pixels; ++k) {
      const unsigned b = layer[4 * k + 3];
      for (std::size_t ch = 0; ch < 3; ++ch) {
        const unsigned v = layer[4 * k + ch] + (b * rgb[3 * k + ch] + 127U) / 255U;
        rgb[3 * k + ch] = static_cast<std::uint8_t>(std::min(v, 255U));
      }
    }
  }

  // Bottom row first in GL: flip.
  Image image;
  image.width_px = w;
  image.height_px = h;
  image.rgb.resize(rgb.size());
  const std::size_t row = static_cast<std::size_t>(w) * 3U;
  for (int y = 0; y < h; ++y) {
    std::copy_n(rgb.data() + static_cast<std::size_t>(h - 1 - y) * row, row,
                image.rgb.data() + static_cast<std::size_t>(y) * row);
  }
  return image;
}

}  // namespace vantage::sim
