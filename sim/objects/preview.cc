#include "sim/objects/preview.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "sim/objects/database_entry.h"
#include "sim/objects/grasps.h"

namespace vantage::sim {
namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;

struct Canvas {
  std::vector<std::array<std::uint8_t, 3>> rgb =
      std::vector<std::array<std::uint8_t, 3>>(kWidth * kHeight, {245, 245, 245});
  std::vector<double> depth = std::vector<double>(kWidth * kHeight, -1e18);

  void Put(int x, int y, double z, std::array<std::uint8_t, 3> c, bool test_depth = true) {
    if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) return;
    const int i = y * kWidth + x;
    if (test_depth && z < depth[i]) return;
    if (test_depth) depth[i] = z;
    rgb[i] = c;
  }
};

// View: camera looks along −d; screen x = right, y = up; depth = towards the camera.
struct View {
  Eigen::Matrix3d R;  // rows: right, up, towards camera
  Eigen::Vector3d centre;
  double scale;
  Eigen::Vector3d Project(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = R * (p - centre);
    return Eigen::Vector3d(kWidth / 2.0 + scale * q.x(), kHeight / 2.0 - scale * q.y(), q.z());
  }
};

void Line(Canvas& canvas, const View& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
          std::array<std::uint8_t, 3> colour) {
  const Eigen::Vector3d pa = view.Project(a);
  const Eigen::Vector3d pb = view.Project(b);
  const int steps =
      static_cast<int>(std::max(std::abs(pb.x() - pa.x()), std::abs(pb.y() - pa.y()))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector3d p = pa + (pb - pa) * (static_cast<double>(s) / steps);
    canvas.Put(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())), p.z(),
               colour, false);
  }
}

void WritePngFile(const std::filesystem::path& path, const Canvas& canvas) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = kWidth;
  image.height = kHeight;
  image.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels;
  pixels.reserve(canvas.rgb.size() * 3);
  for (const auto& c : canvas.rgb) pixels.insert(pixels.end(), c.begin(), c.end());
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels.data(), 0, nullptr)) {
    throw std::runtime_error(path.string() + ": cannot encode PNG");
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, pixels.data(), 0, nullptr)) {
    throw std::runtime_error(path.string() + ": cannot encode PNG");
  }
  bytes.resize(size);
  common::WriteFileAtomically(path, bytes);
}

}  // namespace

void RenderObjectPreview(const planner::ObjectClass& c, const std::filesystem::path& png_file) {
  const TriangleMesh mesh = LoadObjectMesh(c);
  const auto box = BoundingBox(mesh);
  const double az = 35.0 * std::numbers::pi / 180.0;
  const double el = 30.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d towards(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(towards).normalized();
  const Eigen::Vector3d up = towards.cross(right);
  View view;
  view.R.row(0) = right;
  view.R.row(1) = up;
  view.R.row(2) = towards;
  view.centre = 0.5 * (box[0] + box[1]);
  const double size = std::max((box[1] - box[0]).norm(), 0.05);
  view.scale = 0.62 * kHeight / size;

  Canvas canvas;
  const Eigen::Vector3d light = (towards + 0.6 * up + 0.3 * right).normalized();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_M[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_M[t[1]];
    const Eigen::Vector3d& d = mesh.vertices_M[t[2]];
    const Eigen::Vector3d n = (b - a).cross(d - a).normalized();
    const double shade = 0.35 + 0.6 * std::abs(n.dot(light));
    const auto grey = static_cast<std::uint8_t>(std::clamp(200.0 * shade, 0.0, 255.0));
    const std::array<std::uint8_t, 3> colour{grey, grey, static_cast<std::uint8_t>(grey * 0.95)};
    const Eigen::Vector3d p0 = view.Project(a), p1 = view.Project(b), p2 = view.Project(d);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({p0.x(), p1.x(), p2.x()}))));
    const int x1 =
        std::min(kWidth - 1, static_cast<int>(std::ceil(std::max({p0.x(), p1.x(), p2.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({p0.y(), p1.y(), p2.y()}))));
    const int y1 =
        std::min(kHeight - 1, static_cast<int>(std::ceil(std::max({p0.y(), p1.y(), p2.y()}))));
    const double area =
        (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
    if (std::abs(area) < 1e-12) continue;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((p1.x() - px) * (p2.y() - py) - (p2.x() - px) * (p1.y() - py)) / area;
        const double w1 = ((p2.x() - px) * (p0.y() - py) - (p0.x() - px) * (p2.y() - py)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        canvas.Put(x, y, w0 * p0.z() + w1 * p1.z() + w2 * p2.z(), colour);
      }
    }
  }
  // Template points by label, slightly in front of the surface they lie on.
  for (std::size_t i = 0; i < c.cloud.p_O.size(); ++i) {
    const Eigen::Vector3d p = view.Project(c.cloud.p_O[i]);
    std::array<std::uint8_t, 3> colour{230, 120, 20};  // asymmetric
    try {
      const planner::SymmetryType type = c.Symmetry(c.cloud.label[i]).type;
      if (type == planner::SymmetryType::kRevolution) colour = {40, 90, 220};
      if (type == planner::SymmetryType::kNFold) colour = {30, 170, 60};
    } catch (const std::out_of_range&) {
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        canvas.Put(static_cast<int>(p.x()) + dx, static_cast<int>(p.y()) + dy, p.z() + 0.004,
                   colour);
      }
    }
  }
  // Grasps: pad and palm outlines.
  for (const planner::Grasp& g : c.grasps) {
    for (const GripperBox& b : GripperBoxes(g.opening_m)) {
      if (b.name == "finger links") continue;
      const std::array<std::uint8_t, 3> colour = b.name == "palm"
                                                     ? std::array<std::uint8_t, 3>{150, 40, 150}
                                                     : std::array<std::uint8_t, 3>{200, 30, 30};
      Eigen::Vector3d corner[8];
      for (int k = 0; k < 8; ++k) {
        corner[k] =
            g.X_OG * Eigen::Vector3d((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(),
                                     (k & 4) ? b.hi.z() : b.lo.z());
      }
      for (int k = 0; k < 8; ++k) {
        for (int bit = 1; bit < 8; bit <<= 1) {
          if ((k & bit) == 0) Line(canvas, view, corner[k], corner[k | bit], colour);
        }
      }
    }
  }
  WritePngFile(png_file, canvas);
}

}  // namespace vantage::sim
