#pragma once
// Shared by the world tests: the project's PR2 model and the test-shape catalog, each loaded
// once per test binary.

#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"

namespace vantage::sim::testing {

inline const Pr2Model& Pr2() {
  static const Pr2Model model = Pr2Model::LoadDefault();
  return model;
}

inline const ObjectCatalog& Shapes() {
  static const ObjectCatalog catalog = ObjectCatalog::TestShapes();
  return catalog;
}

}  // namespace vantage::sim::testing
