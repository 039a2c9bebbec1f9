#pragma once
/// @file
/// The PR2's tilting laser: a Hokuyo-style line scanner on laser_tilt_link, swept by the tilt
/// joint through `lines` scan lines from tilt_min_rad to tilt_max_rad.
///
/// Laser frame L (laser_tilt_link, as in the PR2 URDF and its Gazebo ray sensor): x forward,
/// z up at zero tilt; beam i leaves the origin of L along (cos α_i, sin α_i, 0) in L, with α_i
/// evenly spaced over [fov_min_rad, fov_max_rad]. The tilt joint turns about y; positive tilt
/// tips the scan plane down.
///
/// The sweep is a pure function of (geometry, laser poses, parameters, seed): the caller (the
/// robot model) supplies X_WL for every line. Each line's range noise comes from its own
/// std::mt19937_64 seeded with (seed, line index), so the result is bit-identical for any
/// thread count.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/scan.h"
#include "sim/core/world_geometry.h"
#include "sim/laser/ray_scene.h"

namespace vantage::sim {

/// Tilt joint limits of the PR2 (laser_tilt_mount_joint), rad.
inline constexpr double kTiltLowerLimitRad = -0.7854;
inline constexpr double kTiltUpperLimitRad = 1.48353;

/// Bounds of a sweep (Validate): lines and beams each at most 10000, and at most 4 million rays
/// (beams × lines; the presets cast 256 000 and 432 400). A ray's hit costs ~50 bytes, so a sweep
/// stays under ~200 MB.
inline constexpr int kMaxLaserLines = 10000;
inline constexpr long long kMaxLaserRays = 4'000'000;

/// Everything that shapes a sweep, except the poses.
struct LaserParams {
  std::string preset = "pr2";  ///< the preset these values came from (informational)
  int beams = 640;             ///< beams per scan line (≥ 1)
  double fov_min_rad = -1.3962634;
  double fov_max_rad = 1.3962634;
  double range_min_m = 0.08;     ///< returns closer than this are not reported; rays start here
  double range_max_m = 10.0;     ///< no return beyond this
  double noise_sigma_m = 0.005;  ///< Gaussian range noise σ (0 for exact ranges)
  /// The sweep: `lines` scan lines at tilts evenly spaced over [tilt_min_rad, tilt_max_rad].
  /// The default covers a 0.5 m-radius table (top at 0.75 m) from a base 0.88–1.4 m from the
  /// table centre (the world's default ring is 0.884 m) at any torso height, objects up to
  /// 0.3 m tall included: the near rim at full torso needs 1.08 rad, the top of a tall object
  /// on the far side at the lowest torso about −0.05 rad.
  double tilt_min_rad = -0.10;
  double tilt_max_rad = 1.15;
  int lines = 400;
  double line_rate_hz = 40.0;  ///< scan lines per second (the Hokuyo's 40 Hz)
  /// The links that tilt with the laser (by BodyGeometry::name), and the one whose frame is the
  /// tilt joint's (the PR2's laser_tilt_mount_joint turns laser_tilt_mount_link about its own
  /// y axis). A WorldGeometry holds one pose per body, and the world poses these at tilt 0; as
  /// the laser tilts, that copy is stale, so the sweep passes through it and casts each line
  /// against these bodies at the line's tilt instead:
  /// X_WB(tilt) = X_WJ · R_y(tilt) · X_WJ⁻¹ · X_WB(0), J = `tilt_joint_body` at tilt 0. A body
  /// that lies wholly on one side of the scan plane (the xy plane of L, which moves with it) is
  /// never hit and is skipped; the PR2's laser_tilt_mount_link box lies 2 cm below it.
  std::vector<std::string> tilting_bodies{"laser_tilt_mount_link", "laser_tilt_link"};
  std::string tilt_joint_body = "laser_tilt_mount_link";

  /// Simulated duration of one sweep: lines / line_rate_hz, s.
  double SweepDuration_s() const { return lines / line_rate_hz; }
  int rays_per_sweep() const { return beams * lines; }
};

/// The PR2 simulator's sensor (Gazebo hokuyo_lx30_laser): 640 beams over ±80°, 0.08–10 m,
/// σ = 5 mm.
LaserParams Pr2LaserParams();
/// The real Hokuyo UTM-30LX: 1081 beams over 270° (0.25° steps), 0.1–30 m, σ = 5 mm (the
/// datasheet's ±30 mm accuracy is a bound, not a σ; we keep the simulator's σ).
LaserParams Utm30lxLaserParams();
/// "pr2" or "utm30lx". @throws std::invalid_argument naming the known presets otherwise.
LaserParams LaserPreset(std::string_view name);

/// Checks every field. @throws std::invalid_argument naming the field and its value, e.g. a tilt
/// range outside [kTiltLowerLimitRad, kTiltUpperLimitRad] or tilt_min_rad > tilt_max_rad.
void Validate(const LaserParams& params);

/// The `lines` tilt angles of the sweep, rad, first to last.
std::vector<double> TiltAngles(const LaserParams& params);
/// Beam i's direction in L, unit.
Eigen::Vector3d BeamDirection_L(const LaserParams& params, int beam);

/// One sweep's output. Points are in sweep order (line by line, beam by beam, misses and
/// self-hits left out). `scan` is what the planner gets; the rest stays in the sim.
struct SweepResult {
  planner::Scan scan;            ///< p_W, origin_W (X_WL's origin of the point's line); no view set
  std::vector<int> hit_body_id;  ///< per point: BodyGeometry::body_id of the body the ray hit
  std::vector<int> line_index;   ///< per point: the scan line it came from
  int rays = 0;                  ///< beams × lines cast
  int self_hits = 0;             ///< rays whose first hit was the robot (filtered out)
  int misses = 0;                ///< rays with no surface within [range_min_m, range_max_m]
  double duration_s = 0.0;       ///< simulated sweep duration (lines / line_rate_hz)
};

/// Writes the sweep's points with their sensor origins and hit body ids (as the labels) to a
/// labelled PCD file (planner/perception/pcd_io.h), atomically.
/// @throws std::runtime_error naming the path when it cannot be written.
void WriteSweepPcd(const std::filesystem::path& path, const SweepResult& sweep);

/// Sweeps the laser once: for line j, beam i, casts from X_WL_per_line[j]'s origin along its
/// rotation times BeamDirection_L(i) over [range_min_m, range_max_m]; a hit on a kRobot body
/// counts as a self-hit and is dropped (the `tilting_bodies` are hit at the line's tilt, see
/// LaserParams); any other hit becomes the point origin + (r + n)·d with n ~ N(0, σ²).
/// X_WL_per_line[j] is the laser pose at TiltAngles(params)[j]. `scan.view` is left default:
/// the caller knows the view.
/// @throws std::invalid_argument if the params are invalid, X_WL_per_line.size() != lines, or
/// threads < 1.
SweepResult Sweep(const RayScene& scene, const WorldGeometry& geometry, const LaserParams& params,
                  const std::vector<Eigen::Isometry3d>& X_WL_per_line, std::uint64_t seed,
                  int threads = 1);

/// Convenience: builds a RayScene (backend kBvh) from `geometry` and sweeps once.
SweepResult Sweep(const WorldGeometry& geometry, const LaserParams& params,
                  const std::vector<Eigen::Isometry3d>& X_WL_per_line, std::uint64_t seed,
                  int threads = 1);

}  // namespace vantage::sim
