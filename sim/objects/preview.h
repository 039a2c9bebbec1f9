#pragma once
/// @file
/// A picture of one database class (`vantage objects show NAME --png FILE`): the mesh shaded,
/// the template points coloured by symmetry label (blue: body of revolution, orange: asymmetric
/// part, green: n-fold), and every grasp drawn as the gripper's pad and palm boxes (outlines).
/// A small software rasteriser (orthographic, z-buffered); no GL context needed.

#include <filesystem>

#include "planner/objects/object_database.h"

namespace vantage::sim {

/// Renders `object_class` from an oblique view (azimuth 35°, elevation 30°) at 800 × 600 and
/// writes a PNG through a temporary file renamed into place.
/// @throws std::runtime_error when the mesh cannot be loaded or the PNG cannot be written.
void RenderObjectPreview(const planner::ObjectClass& object_class,
                         const std::filesystem::path& png_file);

}  // namespace vantage::sim
