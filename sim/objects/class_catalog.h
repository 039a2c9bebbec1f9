#pragma once
/// @file
/// The generated classes' specifications as data: a class catalog file (the project's is
/// assets/classes/kitchen.yaml; the format is in docs/formats.md, "Class catalog") read into the
/// ClassSpecs that GenerateModel builds.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/objects/generator.h"

namespace vantage::sim {

/// The catalog `vantage objects generate` reads by default: $VANTAGE_CLASS_CATALOG when set,
/// else the checkout's assets/classes/kitchen.yaml.
std::filesystem::path DefaultClassCatalogFile();

/// The classes of a catalog file, sorted by name. Every field is required unless the format
/// says otherwise, every number is range-checked, unknown keys are refused.
/// @throws std::runtime_error "FILE:LINE: FIELD: what is wrong" (FIELD such as
///         "mug.handles[0].reach_m") for a missing, unreadable or oversized file, malformed
///         YAML, an unknown or missing key, a value out of range, a field the handle's shape
///         does not take, or a class name that is malformed or given twice.
std::vector<ClassSpec> LoadClassCatalog(const std::filesystem::path& file);

/// LoadClassCatalog on text; `origin` stands for FILE in the messages.
std::vector<ClassSpec> ClassCatalogFromYaml(const std::string& yaml_text,
                                            const std::string& origin);

}  // namespace vantage::sim
