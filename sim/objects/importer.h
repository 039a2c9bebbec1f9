#pragma once
/// @file
/// Making a database entry from any mesh (`vantage objects import`): load (assimp), weld, check
/// it is closed and manifold, move it into the frame O, detect or impose its symmetry, label
/// the template points, decompose it into convex pieces, then the same analysis as generated
/// classes (stable poses checked in Bullet, antipodal grasps).

#include <filesystem>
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

struct ImportOptions {
  std::string name;  ///< class name: lower-case letters, digits, '_' and '-'
  SymmetryChoice symmetry;
  double mass_kg = 0.0;  ///< 0: the enclosed volume at 2400 kg/m³ (ceramic)
  bool verbose = false;
  EntryOptions entry;
};

/// Imports a mesh given in metres with z up. The frame O: the hull face most nearly facing −z
/// becomes the resting face (turned exactly to −z), its area centroid the origin; when the
/// symmetry axis found (or imposed) is vertical, the origin moves onto it. Symmetry `auto` runs
/// DetectSymmetry on an even 2.5 mm surface sample with a tolerance of 4 mm + 2% of the largest
/// horizontal extent; points whose neighbourhood (8 mm) is invariant carry label 0 (revolution
/// or n-fold about the axis), the rest label 1 (none, or n-fold when DetectSymmetry found them
/// repeating). The convex decomposition splits the triangles into 8 sectors about the axis times
/// 3 height bands and takes each cell's hull. @throws std::runtime_error naming the file
/// (missing, unreadable, empty, not a closed manifold) or the option (bad name).
DatabaseEntry ImportMesh(const std::filesystem::path& mesh_file, const ImportOptions& options);

}  // namespace vantage::sim
