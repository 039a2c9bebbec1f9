// `vantage objects generate|import|list|show`: build, import and inspect the object database.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/core/pose.h"
#include "planner/objects/object_database.h"
#include "sim/objects/class_catalog.h"
#include "sim/objects/database_entry.h"
#include "sim/objects/generator.h"
#include "sim/objects/importer.h"
#include "sim/objects/preview.h"
#include "tools/vantage/command.h"

namespace vantage::tools {
namespace {

struct ObjectsOptions {
  std::string db = planner::DefaultObjectDatabaseDir().string();
  std::string catalog = sim::DefaultClassCatalogFile().string();
  std::vector<std::string> only;
  bool verbose = false;
  std::string mesh;
  std::string name;
  std::string symmetry = "auto";
  double mass_kg = 0.0;
  bool mass_given = false;
  double density_kg_m3 = 2400.0;
  std::string fill = "solid";
  double wall_m = 0.003;
  double scale = 1.0;
  std::string up = "+z";
  std::string png;
};

void PrintEntry(const sim::DatabaseEntry& e, const std::string& dir) {
  std::cout << e.model.name << ": " << e.cloud.p_O.size() << " template points, "
            << e.stable_poses.size() << " stable poses, " << e.grasps.size() << " grasps -> " << dir
            << "\n";
  for (const std::string& note : e.notes) std::cout << "  note: " << note << "\n";
}

int Generate(const ObjectsOptions& o) {
  const std::vector<sim::ClassSpec> catalog = sim::LoadClassCatalog(o.catalog);
  for (const std::string& name : o.only) {
    bool known = false;
    for (const sim::ClassSpec& spec : catalog) known = known || spec.name == name;
    if (!known) throw std::runtime_error("--only: no class named '" + name + "' in " + o.catalog);
  }
  sim::EntryOptions options;
  options.verbose = o.verbose;
  for (const sim::ClassSpec& spec : catalog) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), spec.name) == o.only.end()) {
      continue;
    }
    const sim::DatabaseEntry entry = sim::BuildDatabaseEntry(sim::GenerateModel(spec), options);
    PrintEntry(entry, sim::InstallDatabaseEntry(entry, o.db).string());
  }
  return kExitOk;
}

int Import(const ObjectsOptions& o) {
  sim::ImportOptions options;
  options.name = o.name;
  options.symmetry = sim::ParseSymmetryChoice(o.symmetry);
  if (o.mass_given && !(o.mass_kg > 0.0 && o.mass_kg <= 50.0)) {  // NaN fails too
    std::ostringstream what;
    what << "--mass: " << o.mass_kg << " kg is not a finite number in (0, 50]";
    throw std::runtime_error(what.str());
  }
  options.mass_kg = o.mass_kg;
  options.density_kg_m3 = o.density_kg_m3;
  options.fill = sim::ParseMassFill(o.fill);
  options.wall_m = o.wall_m;
  options.scale = o.scale;
  options.R_up = sim::ParseUpAxis(o.up);
  options.progress = &std::cerr;
  options.warnings = &std::cerr;
  options.verbose = o.verbose;
  const sim::DatabaseEntry entry = sim::ImportMesh(o.mesh, options);
  // Staged, read back through the one loader, then moved into place: a failure leaves nothing.
  const std::filesystem::path dir = sim::InstallDatabaseEntry(entry, o.db);
  PrintEntry(entry, dir.string());
  return kExitOk;
}

int List(const ObjectsOptions& o) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(o.db);
  std::printf("%-14s %-22s %8s %7s %6s %6s  %s\n", "class", "extent (m)", "mass kg", "points",
              "poses", "grasps", "symmetry");
  for (const planner::ObjectClass& c : db.classes()) {
    char extent[64];
    std::snprintf(extent, sizeof(extent), "%.3f x %.3f x %.3f", c.extent_m.x(), c.extent_m.y(),
                  c.extent_m.z());
    std::string symmetry;
    for (const planner::SymmetryDef& s : c.symmetries) {
      symmetry += (symmetry.empty() ? "" : ", ") + std::to_string(s.label) + ":" +
                  std::string(planner::ToString(s.type));
      if (s.type == planner::SymmetryType::kNFold) symmetry += "(" + std::to_string(s.order) + ")";
    }
    std::printf("%-14s %-22s %8.3f %7zu %6zu %6zu  %s\n", c.name.c_str(), extent, c.mass_kg,
                c.cloud.p_O.size(), c.stable_poses.size(), c.grasps.size(), symmetry.c_str());
  }
  return kExitOk;
}

int Show(const ObjectsOptions& o) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(o.db);
  const planner::ObjectClass* found = nullptr;
  try {
    found = &db.Find(o.name);
  } catch (const std::out_of_range& e) {
    throw std::runtime_error(e.what());
  }
  const planner::ObjectClass& c = *found;
  std::cout << "class      " << c.name << "\n"
            << "source     " << c.source << "\n"
            << "extent     " << c.extent_m.transpose() << " m\n"
            << "mass       " << c.mass_kg << " kg, centre of mass " << c.com_O.transpose() << " m\n"
            << "mesh       " << c.mesh_file.string() << "\n"
            << "convex     " << c.decomposition_files.size() << " pieces\n";
  std::vector<int> per_label;
  for (const planner::SymmetryDef& s : c.symmetries) {
    int count = 0;
    for (const int l : c.cloud.label) count += l == s.label ? 1 : 0;
    std::cout << "label " << s.label << "    " << planner::ToString(s.type);
    if (s.type != planner::SymmetryType::kNone) {
      std::cout << " about " << s.axis_O.transpose() << " through " << s.point_O.transpose();
    }
    if (s.type == planner::SymmetryType::kNFold) std::cout << ", order " << s.order;
    std::cout << " (" << count << " of " << c.cloud.p_O.size() << " points)\n";
  }
  for (std::size_t i = 0; i < c.stable_poses.size(); ++i) {
    const planner::StablePose& p = c.stable_poses[i];
    const Eigen::Vector3d up = p.R_PO.transpose() * Eigen::Vector3d::UnitZ();
    const double tilt_deg = std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    std::string usable;
    for (const int g : p.grasp_indices) {
      usable += (usable.empty() ? "" : " ") + c.grasps[static_cast<std::size_t>(g)].name;
    }
    std::printf(
        "pose %-5zu probability %.3f, tilt of O's z %.1f deg, z %.4f m, %zu of %zu grasps "
        "usable: %s\n",
        i, p.probability, tilt_deg, p.z_m, p.grasp_indices.size(), c.grasps.size(),
        usable.empty() ? "none" : usable.c_str());
  }
  for (const planner::Grasp& g : c.grasps) {
    const Eigen::Vector3d x = g.X_OG.linear().col(0);
    std::printf("grasp %-4s at (%.3f, %.3f, %.3f) approach (%.2f, %.2f, %.2f) opening %.3f m\n",
                g.name.c_str(), g.X_OG.translation().x(), g.X_OG.translation().y(),
                g.X_OG.translation().z(), x.x(), x.y(), x.z(), g.opening_m);
  }
  if (!o.png.empty()) {
    sim::RenderObjectPreview(c, o.png);
    std::cout << "wrote " << o.png << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddObjectsCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<ObjectsOptions>();
  CLI::App* objects =
      app.add_subcommand("objects", "build, import and inspect the object database");
  objects->require_subcommand(1);
  const std::string db_help = "object database directory (default: the project's assets/objects)";

  CLI::App* generate = objects->add_subcommand(
      "generate",
      "generate the classes of a class catalog (assets/classes/kitchen.yaml) into --db");
  generate->add_option("--db", o->db, db_help);
  generate->add_option("--catalog", o->catalog,
                       "class catalog file (default: the project's assets/classes/kitchen.yaml)");
  generate->add_option("--only", o->only, "generate only these classes");
  generate->add_flag("--verbose", o->verbose, "print what the analysis dropped");
  generate->callback([o, &action] { action = [o] { return Generate(*o); }; });

  CLI::App* import_cmd = objects->add_subcommand("import", "make a database entry from any mesh");
  import_cmd->add_option("MESH", o->mesh, "mesh file (OBJ, PLY, STL, ...; see --scale, --up)")
      ->required();
  import_cmd->add_option("--name", o->name, "class name (the folder under --db)")->required();
  import_cmd->add_option("--symmetry", o->symmetry, "auto | none | revolution-z | n-fold:N")
      ->default_str("auto");
  CLI::Option* mass = import_cmd->add_option(
      "--mass", o->mass_kg, "mass in kg, in (0, 50] (default: from --density and --fill)");
  import_cmd->add_option("--density", o->density_kg_m3,
                         "kg/m^3 for the mass when --mass is not given (default 2400, ceramic)");
  import_cmd
      ->add_option("--fill", o->fill,
                   "solid: density x volume; shell: density x area x --wall (hollow ware)")
      ->default_str("solid");
  import_cmd->add_option("--wall", o->wall_m, "shell wall thickness in m (default 0.003)");
  import_cmd->add_option("--scale", o->scale,
                         "metres per mesh unit, e.g. 0.001 for a mesh in mm (default 1)");
  import_cmd->add_option("--up", o->up, "the mesh axis that points up: +z -z +y -y +x -x")
      ->default_str("+z");
  import_cmd->add_option("--db", o->db, db_help);
  import_cmd->add_flag("--verbose", o->verbose, "print what the analysis dropped");
  import_cmd->callback([o, mass, &action] {
    o->mass_given = mass->count() > 0;
    action = [o] { return Import(*o); };
  });

  CLI::App* list = objects->add_subcommand("list", "one line per class of the database");
  list->add_option("--db", o->db, db_help);
  list->callback([o, &action] { action = [o] { return List(*o); }; });

  CLI::App* show = objects->add_subcommand("show", "summary of one class");
  show->add_option("NAME", o->name, "class name")->required();
  show->add_option("--db", o->db, db_help);
  show->add_option("--png", o->png, "also render the class with its grasps to this PNG");
  show->callback([o, &action] { action = [o] { return Show(*o); }; });
}

}  // namespace vantage::tools
