// `vantage render`: a snapshot of a scene's settled world (sim/render/snapshot.h), optionally
// with a laser cloud from `vantage scan` (target points yellow, the others grey).

#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include "planner/perception/pcd_io.h"
#include "sim/render/snapshot.h"
#include "tools/vantage/command.h"
#include "tools/vantage/scene_view.h"

namespace vantage::tools {

void AddRenderCommand(CLI::App& app, Action& action) {
  CLI::App* cmd =
      app.add_subcommand("render", "render a PNG snapshot of a scene's settled world (OSMesa)");
  struct Args {
    std::string scene;
    std::string cloud;
    std::string camera = "overview";
    std::string size = "640x480";
    std::string view;
    std::string db;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->scene, "scene YAML file (see assets/scenes/)")->required();
  cmd->add_option("--cloud", args->cloud, "a PCD written by `vantage scan` to draw as points");
  cmd->add_option("--camera", args->camera, "overview | robot")->capture_default_str();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--view", args->view,
                  "view pose THETA,H for the robot (default: the scene's start view)");
  cmd->add_option("--db", args->db, "object database directory (default assets/objects)");
  cmd->add_option("--out", args->out, "output PNG file")->required();
  cmd->callback([&action, args] {
    action = [args] {
      if (args->camera != "overview" && args->camera != "robot") {
        throw std::invalid_argument("--camera: unknown camera '" + args->camera +
                                    "' (known: overview, robot)");
      }
      const auto [w, h] = ParsePair(args->size, "--size", 'x');
      if (!(w >= 1 && w <= 8192 && h >= 1 && h <= 8192)) {  // 8192² RGBA: 256 MB
        throw std::invalid_argument("--size: " + args->size +
                                    ": width and height must lie in [1, 8192] pixels");
      }
      if (w != static_cast<int>(w) || h != static_cast<int>(h)) {
        throw std::invalid_argument("--size: expected whole pixels, got '" + args->size + "'");
      }
      sim::SnapshotOverlays overlays;
      planner::LabeledCloud cloud;
      if (!args->cloud.empty()) {
        cloud = planner::ReadLabeledPcd(args->cloud);  // refuses NaN and infinite points
        if (cloud.p_W.empty()) {
          std::cerr << "vantage: warning: " << args->cloud << " holds no points; none drawn\n";
        }
      }

      const SceneWorld sw = BuildSceneWorld(args->scene, args->view, args->db);
      const sim::WorldGeometry geometry = sw.world->Geometry();
      const int target_id = TargetBodyId(geometry, sw.scene.target);
      overlays.points_W = cloud.p_W;
      std::set<std::array<double, 3>> origins;
      for (std::size_t i = 0; i < cloud.p_W.size(); ++i) {
        overlays.point_is_target.push_back(target_id >= 0 && cloud.label[i] == target_id);
        const Eigen::Vector3d& o = cloud.origin_W[i];
        if (origins.insert({o.x(), o.y(), o.z()}).second) overlays.sensor_origins_W.push_back(o);
      }
      const sim::Camera camera =
          args->camera == "overview"
              ? sim::OverviewCamera(geometry)
              : sim::RobotCamera(sw.world->LaserPose(sw.world->view(), 0.0),
                                 Eigen::Vector3d(0.0, 0.0, sw.scene.table.height_m));
      sim::SnapshotRenderer renderer(static_cast<int>(w), static_cast<int>(h));
      const sim::Image image = renderer.Render(geometry, camera, overlays);
      sim::WritePng(args->out, image);
      std::cout << "render: " << image.width_px << "x" << image.height_px << " " << args->camera
                << " view, " << geometry.bodies.size() << " bodies, " << cloud.p_W.size()
                << " points -> " << args->out << "\n";
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
