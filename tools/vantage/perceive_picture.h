#pragma once
// `vantage perceive --png`: a picture of what perception made of a cloud, drawn with the sim's
// off-screen renderer (tools link both libraries; the planner never sees OpenGL).

#include <filesystem>
#include <vector>

#include "planner/objects/object_database.h"
#include "planner/perception/perception.h"

namespace vantage::tools {

/// Two views side by side (each `width_px` × `height_px`): from the sensor's side and from
/// above. The table plane is a grey patch under its inlier points (grey); the target's points
/// are yellow cubes, each obstacle cluster's a colour of its own, the points above the table
/// that no cluster kept small grey cubes; the obstacle primitives magenta wireframes; the best
/// registration of each of up to `max_classes` candidate classes (or of the best-fitting class
/// when none is a candidate) as the class mesh at X_WO, translucent, red for the lowest
/// fitness through green and blue for higher; the sensor origin cyan (when in view).
/// Written atomically as PNG. @throws std::runtime_error when OSMesa or the file fails.
void WritePerceptionPicture(const std::filesystem::path& png, const planner::Observation& obs,
                            const planner::HypothesisSet& set, const planner::ObjectDatabase& db,
                            int width_px = 640, int height_px = 480, int max_classes = 3);

}  // namespace vantage::tools
