// Every dimension of every generated class, in one place. Sizes are the nominal sizes these
// objects are sold by (a "24 cm pan" is 24 cm across the rim; an "11 oz mug" is the standard
// 82 mm × 95 mm sublimation-blank mug) with the other proportions typical of such products;
// they are not measurements of one particular product. Masses are typical for the material.
//
// Confusable pairs, as in the paper: bowl and frying pan share the 24 cm rim and a shallow
// body (they differ once the pan's handle shows); mug and cup share the same body (they differ
// once the mug's handle shows); cooking pot and saucepan are both straight-walled pots (two side
// handles against one long one).

#include <numbers>

#include "sim/objects/generator.h"

namespace vantage::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

BodySpec MugBody() {
  BodySpec b;
  b.bottom_radius_m = 0.041;  // 82 mm diameter
  b.top_radius_m = 0.041;
  b.wall_height_m = 0.093;  // + half the 4 mm rim = 95 mm
  b.curve = 1.0;
  b.wall_m = 0.004;
  b.base_m = 0.007;
  b.wall_bands = 2;
  return b;
}

std::vector<ClassSpec> MakeCatalog() {
  std::vector<ClassSpec> classes;

  {
    ClassSpec c;
    c.name = "bowl";
    c.description = "serving bowl, 24 cm, stoneware; a bowl of revolution with a flat foot";
    c.source =
        "nominal 24 cm serving bowl (rim diameter as sold); 70 mm tall, 110 mm foot, 5 mm wall: "
        "typical proportions of such bowls; 0.75 kg typical for stoneware";
    c.mass_kg = 0.75;
    c.body.bottom_radius_m = 0.055;
    c.body.top_radius_m = 0.12;
    c.body.wall_height_m = 0.0675;
    c.body.curve = 2.2;
    c.body.wall_m = 0.005;
    c.body.base_m = 0.006;
    c.body.wall_bands = 2;
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "cooking_pot";
    c.description = "stock pot, 20 cm, 4 l, stainless steel, two side handles (no lid)";
    c.source =
        "nominal 20 cm stock pot (inner diameter as sold, about 4 l); 130 mm tall; side "
        "handles 70 mm apart standing out 35 mm: typical of such pots; 1.3 kg typical";
    c.mass_kg = 1.3;
    c.body.bottom_radius_m = 0.1;
    c.body.top_radius_m = 0.1;
    c.body.wall_height_m = 0.128;
    c.body.curve = 1.0;
    c.body.wall_m = 0.004;
    c.body.base_m = 0.006;
    c.body.wall_bands = 3;
    for (const double azimuth : {0.0, std::numbers::pi}) {
      HandleSpec h;
      h.shape = HandleSpec::Shape::kSideLoop;
      h.azimuth_rad = azimuth;
      h.z_low_m = 0.108;
      h.reach_m = 0.035;
      h.span_m = 0.07;
      h.width_m = 0.012;
      h.thickness_m = 0.007;
      c.handles.push_back(h);
    }
    c.handle_symmetry_order = 2;  // the two handles face each other
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "cup";
    c.description = "handleless cup (tumbler) with the mug's body";
    c.source =
        "the 11 oz mug's body (82 mm x 95 mm, the standard sublimation-blank size) without a "
        "handle, so that cup and mug agree until the handle shows; 0.30 kg typical ceramic";
    c.mass_kg = 0.30;
    c.body = MugBody();
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "frying_pan";
    c.description = "frying pan, 24 cm, aluminium, one long handle";
    c.source =
        "nominal 24 cm frying pan (rim diameter as sold); 190 mm base, 45 mm deep, 190 mm "
        "handle rising 12 degrees: typical of such pans; 0.9 kg typical for aluminium";
    c.mass_kg = 0.9;
    c.body.bottom_radius_m = 0.095;
    c.body.top_radius_m = 0.12;
    c.body.wall_height_m = 0.043;
    c.body.curve = 1.4;
    c.body.wall_m = 0.004;
    c.body.base_m = 0.005;
    c.body.wall_bands = 1;
    HandleSpec h;
    h.shape = HandleSpec::Shape::kStraight;
    h.azimuth_rad = 0.0;
    h.z_low_m = 0.033;
    h.reach_m = 0.19;
    h.rise_rad = 12.0 * kDeg;
    h.width_m = 0.024;
    h.thickness_m = 0.012;
    c.handles.push_back(h);
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "mug";
    c.description = "11 oz mug, ceramic, one loop handle";
    c.source =
        "standard 11 oz (325 ml) mug, 82 mm x 95 mm (the common sublimation-blank size); loop "
        "handle 56 mm tall standing out 32 mm: typical; 0.34 kg typical ceramic";
    c.mass_kg = 0.34;
    c.body = MugBody();
    HandleSpec h;
    h.shape = HandleSpec::Shape::kLoop;
    h.azimuth_rad = 0.0;
    h.z_low_m = 0.02;
    h.z_high_m = 0.076;
    h.reach_m = 0.032;
    h.width_m = 0.012;
    h.thickness_m = 0.009;
    c.handles.push_back(h);
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "pitcher";
    c.description = "jug, 1.5 l, glass, one loop handle (no spout)";
    c.source =
        "1.5 l jug: 110 mm base narrowing to 96 mm at the rim, 200 mm tall; loop handle 120 mm "
        "tall standing out 45 mm: typical of such jugs; 0.8 kg typical for glass";
    c.mass_kg = 0.8;
    c.body.bottom_radius_m = 0.055;
    c.body.top_radius_m = 0.048;
    c.body.wall_height_m = 0.198;
    c.body.curve = 1.0;
    c.body.wall_m = 0.004;
    c.body.base_m = 0.008;
    c.body.wall_bands = 3;
    HandleSpec h;
    h.shape = HandleSpec::Shape::kLoop;
    h.azimuth_rad = 0.0;
    h.z_low_m = 0.05;
    h.z_high_m = 0.17;
    h.reach_m = 0.045;
    h.width_m = 0.016;
    h.thickness_m = 0.01;
    c.handles.push_back(h);
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "plate";
    c.description = "dinner plate, 26.7 cm (10.5 in), ceramic";
    c.source =
        "standard 10.5 in (267 mm) dinner plate; 170 mm flat well, 24 mm tall, 5 mm thick: "
        "typical; 0.6 kg typical ceramic";
    c.mass_kg = 0.6;
    c.body.bottom_radius_m = 0.085;
    c.body.top_radius_m = 0.1335;
    c.body.wall_height_m = 0.0215;
    c.body.curve = 1.6;
    c.body.wall_m = 0.005;
    c.body.base_m = 0.005;
    c.body.wall_bands = 1;
    classes.push_back(c);
  }
  {
    ClassSpec c;
    c.name = "saucepan";
    c.description = "saucepan, 16 cm, 1.6 l, stainless steel, one long handle (no lid)";
    c.source =
        "nominal 16 cm saucepan (diameter as sold, about 1.6 l); 85 mm tall; 180 mm handle "
        "rising 15 degrees: typical; 0.8 kg typical for stainless steel";
    c.mass_kg = 0.8;
    c.body.bottom_radius_m = 0.08;
    c.body.top_radius_m = 0.08;
    c.body.wall_height_m = 0.083;
    c.body.curve = 1.0;
    c.body.wall_m = 0.004;
    c.body.base_m = 0.006;
    c.body.wall_bands = 2;
    HandleSpec h;
    h.shape = HandleSpec::Shape::kStraight;
    h.azimuth_rad = 0.0;
    h.z_low_m = 0.068;
    h.reach_m = 0.18;
    h.rise_rad = 15.0 * kDeg;
    h.width_m = 0.022;
    h.thickness_m = 0.012;
    c.handles.push_back(h);
    classes.push_back(c);
  }
  return classes;
}

}  // namespace

const std::vector<ClassSpec>& KitchenCatalog() {
  static const std::vector<ClassSpec> catalog = MakeCatalog();
  return catalog;
}

}  // namespace vantage::sim
