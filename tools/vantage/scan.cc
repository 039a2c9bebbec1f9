// `vantage scan`: one sweep of the tilting laser in a scene's settled world, written as a
// labelled PCD (planner/perception/pcd_io.h, written by sim::WriteSweepPcd).

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "planner/objects/object_database.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "sim/world/world.h"
#include "tools/vantage/command.h"
#include "tools/vantage/scene_view.h"

namespace vantage::tools {

void AddScanCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "scan", "sweep the tilting laser once from a view of a scene's settled world; write a PCD");
  struct Args {
    std::string scene;
    std::string view;
    std::string preset = "pr2";
    std::string tilt;
    int lines = 0;
    std::string backend = "bvh";
    std::string db;
    long long seed = -1;
    int threads = 2;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->scene, "scene YAML file (see assets/scenes/)")->required();
  cmd->add_option("--view", args->view,
                  "view pose THETA,H: base angle (rad) and torso height (m); default: the "
                  "scene's start view");
  cmd->add_option("--preset", args->preset, "laser preset: pr2 | utm30lx")->capture_default_str();
  cmd->add_option("--tilt", args->tilt, "tilt range A,B in rad (default: the preset's sweep)");
  CLI::Option* lines =
      cmd->add_option("--lines", args->lines, "scan lines of the sweep (default: the preset's)");
  cmd->add_option("--backend", args->backend, "ray backend: bvh | bullet")->capture_default_str();
  cmd->add_option("--db", args->db, "object database directory (default assets/objects)");
  cmd->add_option("--seed", args->seed, "range-noise seed (default: the scene's seed)");
  cmd->add_option("--threads", args->threads, "threads (the cloud does not depend on it)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output PCD file")->required();
  cmd->callback([&action, args, lines] {
    action = [args, lines] {
      sim::LaserParams laser = sim::LaserPreset(args->preset);
      if (!args->tilt.empty()) {
        const auto [a, b] = ParsePair(args->tilt, "--tilt");
        laser.tilt_min_rad = a;
        laser.tilt_max_rad = b;
      }
      if (lines->count() > 0) laser.lines = args->lines;
      sim::Validate(laser);
      const sim::RayBackend backend = sim::ParseRayBackend(args->backend);
      if (args->threads < 1) throw std::invalid_argument("--threads must be at least 1");

      const SceneWorld sw = BuildSceneWorld(args->scene, args->view, args->db);
      std::vector<Eigen::Isometry3d> X_WL;
      for (double tilt : sim::TiltAngles(laser)) {
        X_WL.push_back(sw.world->LaserPose(sw.world->view(), tilt));
      }
      const sim::WorldGeometry geometry = sw.world->Geometry();
      const sim::RayScene rays(geometry, backend);
      const std::uint64_t seed =
          args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : sw.scene.seed;
      sim::SweepResult sweep = sim::Sweep(rays, geometry, laser, X_WL, seed, args->threads);
      sweep.scan.view = sw.world->view();
      sim::WriteSweepPcd(args->out, sweep);

      const int target_id = TargetBodyId(geometry, sw.scene.target);
      int target_points = 0;
      for (int id : sweep.hit_body_id) target_points += id == target_id && id >= 0 ? 1 : 0;
      std::cout << "scan: " << sweep.scan.p_W.size() << " points of " << sweep.rays << " rays ("
                << sweep.misses << " misses, " << sweep.self_hits << " self-hits filtered), "
                << target_points << " on the target '" << sw.scene.target << "'; view "
                << sweep.scan.view.base_angle_rad << " rad, " << sweep.scan.view.torso_m
                << " m; tilt " << laser.tilt_min_rad << ".." << laser.tilt_max_rad << " rad in "
                << laser.lines << " lines (" << sweep.duration_s << " s at " << laser.line_rate_hz
                << " lines/s); " << rays.triangle_count() << " triangles ("
                << sim::RayBackendName(backend) << ") -> " << args->out << "\n";
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
