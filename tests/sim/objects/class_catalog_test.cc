// The class catalog: the shipped file loads into the eight kitchen classes with the dimensions
// the database was generated from; a malformed entry is refused naming the file, the line and
// the field.

#include "sim/objects/class_catalog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string>

#include "tests/test_support.h"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const ClassSpec& Named(const std::vector<ClassSpec>& catalog, const std::string& name) {
  for (const ClassSpec& c : catalog) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no class " + name);
}

TEST(ClassCatalogTest, ShippedCatalogLoads) {
  const fs::path file = testing::SourceDir() / "assets" / "classes" / "kitchen.yaml";
  if (std::getenv("VANTAGE_CLASS_CATALOG") == nullptr) {
    EXPECT_EQ(DefaultClassCatalogFile(), file);
  }
  const std::vector<ClassSpec> catalog = LoadClassCatalog(file);
  std::vector<std::string> names;
  for (const ClassSpec& c : catalog) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"bowl", "cooking_pot", "cup", "frying_pan", "mug",
                                             "pitcher", "plate", "saucepan"}));
  // Mug and cup share one body (an alias in the file): they agree until the handle shows.
  const ClassSpec& mug = Named(catalog, "mug");
  const ClassSpec& cup = Named(catalog, "cup");
  EXPECT_EQ(mug.body.bottom_radius_m, cup.body.bottom_radius_m);
  EXPECT_EQ(mug.body.wall_height_m, cup.body.wall_height_m);
  EXPECT_EQ(mug.body.base_m, 0.007);
  EXPECT_TRUE(cup.handles.empty());
  ASSERT_EQ(mug.handles.size(), 1U);
  EXPECT_EQ(mug.handles[0].shape, HandleSpec::Shape::kLoop);
  EXPECT_EQ(mug.handles[0].z_high_m, 0.076);
  // Degrees in the file, radians held: exactly the values the generator was written with.
  const ClassSpec& pot = Named(catalog, "cooking_pot");
  ASSERT_EQ(pot.handles.size(), 2U);
  EXPECT_EQ(pot.handles[1].azimuth_rad, std::numbers::pi);
  EXPECT_EQ(pot.handle_symmetry_order, 2);
  EXPECT_EQ(Named(catalog, "frying_pan").handles.at(0).rise_rad, 12.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(Named(catalog, "bowl").mass_kg, 0.75);
}

// The shipped file with one edit (a regex replacement of its first match), as a file.
fs::path EditedCatalog(const std::string& pattern, const std::string& replacement) {
  std::ifstream in(testing::SourceDir() / "assets" / "classes" / "kitchen.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                std::regex_constants::format_first_only);
  EXPECT_NE(edited, text) << pattern;
  const fs::path file = fs::temp_directory_path() / "vantage_class_catalog_test.yaml";
  std::ofstream(file) << edited;
  return file;
}

std::string LoadError(const fs::path& file) {
  try {
    LoadClassCatalog(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded";
  return "";
}

TEST(ClassCatalogTest, MalformedEntryNamesFileLineAndField) {
  // The mug's handle reaching -32 mm (line 106 of the file).
  const fs::path file = EditedCatalog("reach_m: 0.032", "reach_m: -0.032");
  EXPECT_EQ(LoadError(file), file.string() +
                                 ":106: mug.handles[0].reach_m: bad value '-0.032': must be "
                                 "finite and lie in (0, 1]");
  fs::remove(file);
}

TEST(ClassCatalogTest, EveryKindOfBadFieldIsRefused) {
  struct Case {
    std::string pattern, replacement, message;
  };
  const std::vector<Case> cases = {
      {"mass_kg: 0.75", "mass_kg: heavy", "bowl.mass_kg: bad value 'heavy': not a number"},
      {"mass_kg: 0.75", "mass_kg: 80",
       "bowl.mass_kg: bad value '80': must be finite and lie in "
       "(0, 50]"},
      {"wall_bands: 2", "wall_bands: 2.5", "bowl.body.wall_bands: bad value '2.5': not an integer"},
      {"      curve: 2.2\n", "", "bowl.body.curve: missing"},
      {"curve: 2.2", "curvature: 2.2", "bowl.body.curvature: unknown key (known: bottom_radius_m"},
      {"bottom_radius_m: 0.055", "bottom_radius_m: 0.004",
       "bowl.body.wall_m: must be less than the bottom and top radii"},
      {"shape: loop", "shape: spiral", "mug.handles[0].shape: must be loop, side_loop or straight"},
      {"z_high_m: 0.076", "span_m: 0.076",
       "mug.handles[0].span_m: unknown key (known: "
       "azimuth_deg, z_low_m, reach_m, width_m, thickness_m, "
       "z_high_m, shape)"},
      {"z_high_m: 0.076", "z_high_m: 0.01", "mug.handles[0].z_high_m: must exceed z_low_m"},
      {"rise_deg: 12", "rise_deg: 95",
       "frying_pan.handles[0].rise_deg: bad value '95': must be "
       "finite and lie in [-89, 89]"},
      {"handle_symmetry_order: 2", "handle_symmetry_order: 1",
       "cooking_pot.handle_symmetry_order: must be 0 (asymmetric handles) or at least 2"},
      {"name: saucepan", "name: Sauce Pan", "classes[7].name: bad value 'Sauce Pan': not a class"},
      {"name: saucepan", "name: bowl", "classes[7].name: 'bowl' is also classes[0]"},
      {"    description: \"dinner plate, 26.7 cm \\(10.5 in\\), ceramic\"\n", "",
       "plate.description: missing"},
      {"version: 1", "version: 2", "version: must be 1"},
      {"version: 1", "version: 1\nextra: 0", "extra: unknown key (known: version, classes)"},
      {"name: bowl", "name: [bowl", ""},  // malformed YAML: the parser's message, with the line
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pattern + " -> " + c.replacement);
    const fs::path file = EditedCatalog(c.pattern, c.replacement);
    const std::string message = LoadError(file);
    EXPECT_THAT(message, ::testing::StartsWith(file.string() + ":"));
    EXPECT_THAT(message, HasSubstr(c.message));
    fs::remove(file);
  }
}

TEST(ClassCatalogTest, MissingFileIsNamed) {
  const fs::path file = fs::temp_directory_path() / "vantage_no_such_catalog.yaml";
  fs::remove(file);
  EXPECT_THAT(LoadError(file), HasSubstr(file.string() + ": class catalog: "));
}

}  // namespace
}  // namespace vantage::sim
