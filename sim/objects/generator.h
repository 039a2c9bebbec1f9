#pragma once
/// @file
/// The kitchen-object generator: bodies of revolution (a wall profile turned about z) plus swept
/// handles. The classes' dimensions are data: a class catalog file (sim/objects/class_catalog.h,
/// the project's assets/classes/kitchen.yaml).

#include <string>
#include <vector>

#include "sim/objects/database_entry.h"

namespace vantage::sim {

/// A thin-walled body of revolution about z, standing on z = 0. The outer wall's radius is
/// r(z) = bottom + (top − bottom)·(1 − (1 − z/h)^curve) for z in [0, h] (curve 1: a straight
/// cone; 2 and up: a rounded bowl), the rim is a half-round of the wall's thickness on top (so
/// the full height is h + wall/2), the inside has a flat floor `base` above z = 0.
struct BodySpec {
  double bottom_radius_m = 0.0;
  double top_radius_m = 0.0;
  double wall_height_m = 0.0;  ///< h
  double curve = 1.0;
  double wall_m = 0.004;
  double base_m = 0.005;
  int wall_bands = 2;  ///< height bands of the convex decomposition
};

/// A handle: a tube of elliptical cross-section swept along a path whose ends sit inside the
/// body's wall (at mid-wall radius). Angles are about z from +x.
struct HandleSpec {
  enum class Shape {
    kLoop,      ///< a C in the vertical plane through the axis (mug, pitcher)
    kSideLoop,  ///< a C in a horizontal plane (cooking-pot side handle)
    kStraight,  ///< a straight bar rising outwards (pan, saucepan)
  };
  Shape shape = Shape::kLoop;
  double azimuth_rad = 0.0;
  double z_low_m = 0.0;      ///< kLoop: lower attachment; others: the attachment height
  double z_high_m = 0.0;     ///< kLoop: upper attachment
  double reach_m = 0.0;      ///< how far it stands out from the wall (kStraight: its length)
  double span_m = 0.0;       ///< kSideLoop: distance between the two attachment points
  double rise_rad = 0.0;     ///< kStraight: upward tilt
  double width_m = 0.0;      ///< cross-section across the path, in the handle's plane normal
  double thickness_m = 0.0;  ///< cross-section in the handle's plane
};

/// One class: what it is, where its numbers come from, its body and handles.
struct ClassSpec {
  std::string name;
  std::string description;
  std::string source;
  double mass_kg = 0.0;
  BodySpec body;
  std::vector<HandleSpec> handles;
  /// 0: the handles are asymmetric (symmetry none); n ≥ 2: they repeat n-fold about z.
  int handle_symmetry_order = 0;
};

/// Segments around z of every body of revolution.
inline constexpr int kRevolutionSegments = 48;
/// Sectors around z of a body's convex decomposition.
inline constexpr int kDecompositionSectors = 8;

/// Builds the model of a class: body (label 0, revolution about z through the origin) and
/// handles (label 1, no symmetry). @throws std::runtime_error naming the class when a handle's
/// ends do not sit inside the wall or a shell is not closed.
ObjectModel GenerateModel(const ClassSpec& spec);

/// Symmetry labels the generator and the importer use (documented in every object.yaml).
inline constexpr int kLabelRevolution = 0;  ///< body of revolution: yaw about its axis is free
inline constexpr int kLabelAsymmetric = 1;  ///< asymmetric part (a handle): pins the pose down

}  // namespace vantage::sim
