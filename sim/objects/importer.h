#pragma once
/// @file
/// Making a database entry from any mesh (`vantage objects import`): load (assimp), weld, check
/// it is closed and manifold, move it into the frame O, detect or impose its symmetry, label
/// the template points, decompose it into convex pieces, then the same analysis as generated
/// classes (stable poses checked in Bullet, antipodal grasps).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "sim/objects/database_entry.h"
#include "sim/objects/symmetry.h"

namespace vantage::sim {

/// The `--symmetry` choice.
struct SymmetryChoice {
  enum class Kind { kAuto, kNone, kRevolutionZ, kNFold };
  Kind kind = Kind::kAuto;
  int order = 0;  ///< kNFold: n ≥ 2
};

/// Parses "auto", "none", "revolution-z" or "n-fold:N" (N ≥ 2).
/// @throws std::runtime_error "--symmetry: unknown symmetry '...' (...)" otherwise.
SymmetryChoice ParseSymmetryChoice(const std::string& text);

/// How the mass is found when `mass_kg` is not given: the density times the enclosed volume
/// (solid) or times the surface area and a wall thickness (shell: a pitcher, a pot, a bowl).
enum class MassFill { kSolid, kShell };

/// Parses "solid" or "shell". @throws std::runtime_error "--fill: ..." otherwise.
MassFill ParseMassFill(const std::string& text);

/// Parses the `--up` axis: "+z" (or "z"), "-z", "+y", "-y", "+x", "-x": the mesh axis that
/// points up, turned onto +z. @throws std::runtime_error "--up: ..." otherwise.
Eigen::Matrix3d ParseUpAxis(const std::string& text);

/// Bounds of an import (ImportMesh refuses beyond them before the slow analysis): at most
/// 300 000 triangles (a 16 384-face YCB scan imports in seconds; the analysis grows with the
/// count), and a largest extent in [kMinImportExtent_m, kMaxImportExtent_m] after scaling
/// (a tabletop object; outside [0.03, 0.6] m a warning).
inline constexpr std::size_t kMaxImportTriangles = 300'000;
inline constexpr double kMinImportExtent_m = 0.01;
inline constexpr double kMaxImportExtent_m = 1.0;

struct ImportOptions {
  std::string name;  ///< class name: lower-case letters, digits, '_' and '-'
  SymmetryChoice symmetry;
  double mass_kg = 0.0;           ///< 0: from density and fill; else in (0, 50] kg
  double density_kg_m3 = 2400.0;  ///< ceramic; in (0, 25000]
  MassFill fill = MassFill::kSolid;
  double wall_m = 0.003;  ///< kShell: the wall thickness, in (0, 0.05] m
  double scale = 1.0;     ///< the mesh's units in m (0.001 for a mesh in mm), in (0, 1000]
  Eigen::Matrix3d R_up = Eigen::Matrix3d::Identity();  ///< applied after scaling (ParseUpAxis)
  bool verbose = false;
  /// Progress lines ("import: <stage> (<seconds> s)") go here when not null.
  std::ostream* progress = nullptr;
  /// Warnings (size outside the tabletop range) go here when not null.
  std::ostream* warnings = nullptr;
  EntryOptions entry;
};

/// Imports a mesh given in `scale` m per unit with `R_up` turning its up axis onto z. The frame O:
/// the hull face most nearly facing −z becomes the resting face (turned exactly to −z), its area
/// centroid the origin; when the symmetry axis found (or imposed) is vertical, the origin moves
/// onto it. Symmetry `auto` runs DetectSymmetry on an even 2.5 mm surface sample with a tolerance
/// of 4 mm + 2% of the largest horizontal extent; points whose neighbourhood (8 mm) is invariant
/// carry label 0 (revolution or n-fold about the axis), the rest label 1 (none, or n-fold when
/// DetectSymmetry found them repeating). The convex decomposition splits the triangles into 8
/// sectors about the axis times 3 height bands and takes each cell's hull. @throws
/// std::runtime_error naming the file (missing, unreadable, empty, NaN vertices, not a closed
/// manifold, more than kMaxImportTriangles, a size outside the extent range) or the option (bad
/// name, scale, mass, density, wall).
DatabaseEntry ImportMesh(const std::filesystem::path& mesh_file, const ImportOptions& options);

}  // namespace vantage::sim
