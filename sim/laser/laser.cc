#include "sim/laser/laser.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace vantage::sim {

LaserParams Pr2LaserParams() { return LaserParams{}; }

LaserParams Utm30lxLaserParams() {
  LaserParams params;
  params.preset = "utm30lx";
  params.beams = 1081;
  params.fov_min_rad = -135.0 * std::numbers::pi / 180.0;
  params.fov_max_rad = 135.0 * std::numbers::pi / 180.0;
  params.range_min_m = 0.1;
  params.range_max_m = 30.0;
  return params;
}

LaserParams LaserPreset(std::string_view name) {
  if (name == "pr2") return Pr2LaserParams();
  if (name == "utm30lx") return Utm30lxLaserParams();
  throw std::invalid_argument("unknown laser preset '" + std::string(name) +
                              "' (known: pr2, utm30lx)");
}

namespace {

[[noreturn]] void Bad(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << std::setprecision(12) << "laser parameter " << field << " = " << value << ": " << rule;
  throw std::invalid_argument(message.str());
}

}  // namespace

void Validate(const LaserParams& p) {
  if (p.beams < 1) Bad("beams", p.beams, "must be at least 1");
  if (!(p.fov_min_rad <= p.fov_max_rad)) Bad("fov_min_rad", p.fov_min_rad, "must be ≤ fov_max_rad");
  if (!(p.fov_max_rad - p.fov_min_rad <= 2.0 * std::numbers::pi)) {
    Bad("fov_max_rad", p.fov_max_rad, "field of view must not exceed 2π");
  }
  if (!(p.range_min_m >= 0.0)) Bad("range_min_m", p.range_min_m, "must be ≥ 0");
  if (!(p.range_max_m > p.range_min_m) || !std::isfinite(p.range_max_m))
    Bad("range_max_m", p.range_max_m, "must exceed range_min_m");
  if (!(p.noise_sigma_m >= 0.0)) Bad("noise_sigma_m", p.noise_sigma_m, "must be ≥ 0");
  if (p.lines < 1 || p.lines > kMaxLaserLines) {
    Bad("lines", p.lines, "must lie in [1, " + std::to_string(kMaxLaserLines) + "]");
  }
  if (p.beams > kMaxLaserLines) {
    Bad("beams", p.beams, "must lie in [1, " + std::to_string(kMaxLaserLines) + "]");
  }
  if (static_cast<long long>(p.beams) * p.lines > kMaxLaserRays) {
    Bad("lines", p.lines,
        "beams x lines = " + std::to_string(static_cast<long long>(p.beams) * p.lines) +
            " rays, more than the " + std::to_string(kMaxLaserRays) +
            " a sweep may cast (about 50 bytes of memory each)");
  }
  if (!(p.line_rate_hz > 0.0)) Bad("line_rate_hz", p.line_rate_hz, "must be positive");
  constexpr double kSlack = 1e-9;
  const std::string limits = "the tilt joint's limits are [" + std::to_string(kTiltLowerLimitRad) +
                             ", " + std::to_string(kTiltUpperLimitRad) + "] rad";
  if (!(p.tilt_min_rad >= kTiltLowerLimitRad - kSlack && p.tilt_min_rad <= kTiltUpperLimitRad)) {
    Bad("tilt_min_rad", p.tilt_min_rad, limits);
  }
  if (!(p.tilt_max_rad <= kTiltUpperLimitRad + kSlack && p.tilt_max_rad >= kTiltLowerLimitRad)) {
    Bad("tilt_max_rad", p.tilt_max_rad, limits);
  }
  if (!(p.tilt_min_rad <= p.tilt_max_rad))
    Bad("tilt_min_rad", p.tilt_min_rad, "must be ≤ tilt_max_rad");
}

std::vector<double> TiltAngles(const LaserParams& params) {
  std::vector<double> tilts(static_cast<std::size_t>(std::max(params.lines, 0)));
  for (int j = 0; j < params.lines; ++j) {
    tilts[j] = params.lines == 1
                   ? params.tilt_min_rad
                   : params.tilt_min_rad +
                         (params.tilt_max_rad - params.tilt_min_rad) * j / (params.lines - 1);
  }
  return tilts;
}

Eigen::Vector3d BeamDirection_L(const LaserParams& params, int beam) {
  const double alpha = params.beams == 1
                           ? 0.5 * (params.fov_min_rad + params.fov_max_rad)
                           : params.fov_min_rad + (params.fov_max_rad - params.fov_min_rad) * beam /
                                                      (params.beams - 1);
  return {std::cos(alpha), std::sin(alpha), 0.0};
}

namespace {

// A body that tilts with the laser, posed at tilt 0 as X_WB0, at `tilt_rad`: the joint turns
// about the y axis of its frame J (X_WJ at tilt 0).
Eigen::Isometry3d TiltedPose(const Eigen::Isometry3d& X_WJ, const Eigen::Isometry3d& X_WB0,
                             double tilt_rad) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X_WJ * R * X_WJ.inverse() * X_WB0;
}

// One line's share of the result, assembled by whichever thread swept the line.
struct LineResult {
  std::vector<Eigen::Vector3d> p_W;
  std::vector<int> body_id;
  int self_hits = 0;
  int misses = 0;
};

// The links that tilt with the laser (LaserParams::tilting_bodies), found in the geometry.
struct TiltingLinks {
  std::vector<bool> stale;  // per body index: its copy in the scene is at tilt 0
  Eigen::Isometry3d X_WJ;   // the tilt joint's frame at tilt 0
  std::vector<int> cast;    // bodies that can meet the scan plane
};

TiltingLinks FindTiltingLinks(const WorldGeometry& geometry, const LaserParams& params,
                              const std::vector<Eigen::Isometry3d>& X_WL_per_line,
                              const std::vector<double>& tilts) {
  TiltingLinks links;
  int joint = -1;
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    if (geometry.bodies[b].name == params.tilt_joint_body) joint = static_cast<int>(b);
  }
  if (joint < 0) return links;  // no tilt joint link in this world: nothing tilts
  links.X_WJ = geometry.bodies[joint].X_WB;
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    const BodyGeometry& body = geometry.bodies[b];
    if (std::find(params.tilting_bodies.begin(), params.tilting_bodies.end(), body.name) ==
        params.tilting_bodies.end()) {
      continue;
    }
    links.stale.resize(geometry.bodies.size(), false);
    links.stale[b] = true;
    if (!body.mesh || body.mesh->empty() || X_WL_per_line.empty()) continue;
    // In L the body does not move. Which side of the scan plane (z_L = 0) is each vertex on?
    const Eigen::Isometry3d X_WB = TiltedPose(links.X_WJ, body.X_WB, tilts.front());
    const Eigen::Isometry3d X_LB = X_WL_per_line.front().inverse() * X_WB;
    bool below = false, above = false;
    for (const Eigen::Vector3d& v_B : body.mesh->vertices_M) {
      const double z_L = (X_LB * v_B).z();
      below = below || z_L <= 0.0;
      above = above || z_L >= 0.0;
    }
    if (below && above) links.cast.push_back(static_cast<int>(b));
  }
  return links;
}

void SweepLine(const RayScene& scene, const WorldGeometry& geometry, const LaserParams& params,
               const std::vector<Eigen::Vector3d>& beams_L, const Eigen::Isometry3d& X_WL,
               const TiltingLinks& tilting, double tilt_rad, std::uint64_t seed, int line,
               std::vector<Ray>& rays, std::vector<RayHit>& hits, LineResult& out) {
  const Eigen::Vector3d origin_W = X_WL.translation();
  for (int i = 0; i < params.beams; ++i) {
    rays[i].origin_W = origin_W;
    rays[i].direction_W = X_WL.linear() * beams_L[i];
    rays[i].t_min = params.range_min_m;
    rays[i].t_max = params.range_max_m;
  }
  scene.CastBatch(rays, hits, 1);
  if (!tilting.stale.empty()) {
    // The scene's copies of the tilting links are at tilt 0: pass through them...
    for (int i = 0; i < params.beams; ++i) {
      for (int pass = 0; pass < 8 && hits[i].hit() && tilting.stale[hits[i].body_index]; ++pass) {
        Ray onward = rays[i];
        onward.t_min = hits[i].distance_m + 1e-5;
        hits[i] = scene.Cast(onward);
      }
      if (hits[i].hit() && tilting.stale[hits[i].body_index]) hits[i] = RayHit{};
    }
    // ... and meet them where they are at this line's tilt.
    if (!tilting.cast.empty()) {
      WorldGeometry tilted;
      for (int b : tilting.cast) {
        BodyGeometry body = geometry.bodies[b];
        body.X_WB = TiltedPose(tilting.X_WJ, body.X_WB, tilt_rad);
        tilted.bodies.push_back(std::move(body));
      }
      const RayScene links(tilted, RayBackend::kBvh);
      for (int i = 0; i < params.beams; ++i) {
        const RayHit own = links.Cast(rays[i]);
        if (own.hit() && (!hits[i].hit() || own.distance_m < hits[i].distance_m)) {
          hits[i].distance_m = own.distance_m;
          hits[i].body_index = tilting.cast[own.body_index];
        }
      }
    }
  }
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32U),
                    static_cast<std::uint32_t>(line)};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < params.beams; ++i) {
    // One draw per beam whether or not it hits, so a line's noise does not depend on the scene.
    const double n = params.noise_sigma_m * noise(rng);
    const RayHit& hit = hits[i];
    if (!hit.hit()) {
      ++out.misses;
      continue;
    }
    const BodyGeometry& body = geometry.bodies[hit.body_index];
    if (body.kind == BodyKind::kRobot) {
      ++out.self_hits;
      continue;
    }
    out.p_W.push_back(origin_W + (hit.distance_m + n) * rays[i].direction_W);
    out.body_id.push_back(body.body_id);
  }
}

}  // namespace

SweepResult Sweep(const RayScene& scene, const WorldGeometry& geometry, const LaserParams& params,
                  const std::vector<Eigen::Isometry3d>& X_WL_per_line, std::uint64_t seed,
                  int threads) {
  Validate(params);
  if (static_cast<int>(X_WL_per_line.size()) != params.lines) {
    throw std::invalid_argument("Sweep: " + std::to_string(X_WL_per_line.size()) +
                                " laser poses for " + std::to_string(params.lines) + " lines");
  }
  if (threads < 1) throw std::invalid_argument("Sweep: threads must be at least 1");
  std::vector<Eigen::Vector3d> beams_L(params.beams);
  for (int i = 0; i < params.beams; ++i) beams_L[i] = BeamDirection_L(params, i);

  const std::vector<double> tilts = TiltAngles(params);
  const TiltingLinks tilting = FindTiltingLinks(geometry, params, X_WL_per_line, tilts);
  std::vector<LineResult> lines(params.lines);
  const int workers = std::min(threads, params.lines);
  auto block = [&](int w) {
    std::vector<Ray> rays(params.beams);
    std::vector<RayHit> hits(params.beams);
    const int begin = params.lines * w / workers;
    const int end = params.lines * (w + 1) / workers;
    for (int j = begin; j < end; ++j) {
      SweepLine(scene, geometry, params, beams_L, X_WL_per_line[j], tilting, tilts[j], seed, j,
                rays, hits, lines[j]);
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(block, w);
    block(0);
  }

  SweepResult result;
  result.rays = params.rays_per_sweep();
  result.duration_s = params.SweepDuration_s();
  std::size_t total = 0;
  for (const LineResult& line : lines) total += line.p_W.size();
  result.scan.p_W.reserve(total);
  result.scan.origin_W.reserve(total);
  result.hit_body_id.reserve(total);
  result.line_index.reserve(total);
  for (int j = 0; j < params.lines; ++j) {
    const LineResult& line = lines[j];
    result.scan.p_W.insert(result.scan.p_W.end(), line.p_W.begin(), line.p_W.end());
    result.scan.origin_W.insert(result.scan.origin_W.end(), line.p_W.size(),
                                X_WL_per_line[j].translation());
    result.hit_body_id.insert(result.hit_body_id.end(), line.body_id.begin(), line.body_id.end());
    result.line_index.insert(result.line_index.end(), line.p_W.size(), j);
    result.self_hits += line.self_hits;
    result.misses += line.misses;
  }
  return result;
}

SweepResult Sweep(const WorldGeometry& geometry, const LaserParams& params,
                  const std::vector<Eigen::Isometry3d>& X_WL_per_line, std::uint64_t seed,
                  int threads) {
  const RayScene scene(geometry, RayBackend::kBvh);
  return Sweep(scene, geometry, params, X_WL_per_line, seed, threads);
}

}  // namespace vantage::sim
