# The generated kitchen classes: every dimension of every class `vantage objects generate`
# builds into the object database (assets/objects/). Format: docs/formats.md#class-catalog.
#
# Sizes are the nominal sizes these objects are sold by (a "24 cm pan" is 24 cm across the rim;
# an "11 oz mug" is the standard 82 mm x 95 mm sublimation-blank mug) with the other proportions
# typical of such products; they are not measurements of one particular product. Masses are
# typical for the material.
#
# Confusable pairs, as in the paper: bowl and frying pan share the 24 cm rim and a shallow body
# (they differ once the pan's handle shows); mug and cup share the same body (&mug_body: they
# differ once the mug's handle shows); cooking pot and saucepan are both straight-walled pots (two
# side handles against one long one).
version: 1
classes:
  - name: bowl
    description: "serving bowl, 24 cm, stoneware; a bowl of revolution with a flat foot"
    source: "nominal 24 cm serving bowl (rim diameter as sold); 70 mm tall, 110 mm foot, 5 mm
      wall: typical proportions of such bowls; 0.75 kg typical for stoneware"
    mass_kg: 0.75
    body:
      bottom_radius_m: 0.055
      top_radius_m: 0.12
      wall_height_m: 0.0675
      curve: 2.2
      wall_m: 0.005
      base_m: 0.006
      wall_bands: 2

  - name: cooking_pot
    description: "stock pot, 20 cm, 4 l, stainless steel, two side handles (no lid)"
    source: "nominal 20 cm stock pot (inner diameter as sold, about 4 l); 130 mm tall; side
      handles 70 mm apart standing out 35 mm: typical of such pots; 1.3 kg typical"
    mass_kg: 1.3
    body:
      bottom_radius_m: 0.1
      top_radius_m: 0.1
      wall_height_m: 0.128
      curve: 1.0
      wall_m: 0.004
      base_m: 0.006
      wall_bands: 3
    handles:
      - shape: side_loop
        azimuth_deg: 0
        z_low_m: 0.108
        reach_m: 0.035
        span_m: 0.07
        width_m: 0.012
        thickness_m: 0.007
      - shape: side_loop
        azimuth_deg: 180
        z_low_m: 0.108
        reach_m: 0.035
        span_m: 0.07
        width_m: 0.012
        thickness_m: 0.007
    handle_symmetry_order: 2  # the two handles face each other

  - name: cup
    description: "handleless cup (tumbler) with the mug's body"
    source: "the 11 oz mug's body (82 mm x 95 mm, the standard sublimation-blank size) without a
      handle, so that cup and mug agree until the handle shows; 0.30 kg typical ceramic"
    mass_kg: 0.30
    body: &mug_body
      bottom_radius_m: 0.041  # 82 mm diameter
      top_radius_m: 0.041
      wall_height_m: 0.093  # + half the 4 mm rim = 95 mm
      curve: 1.0
      wall_m: 0.004
      base_m: 0.007
      wall_bands: 2

  - name: frying_pan
    description: "frying pan, 24 cm, aluminium, one long handle"
    source: "nominal 24 cm frying pan (rim diameter as sold); 190 mm base, 45 mm deep, 190 mm
      handle rising 12 degrees: typical of such pans; 0.9 kg typical for aluminium"
    mass_kg: 0.9
    body:
      bottom_radius_m: 0.095
      top_radius_m: 0.12
      wall_height_m: 0.043
      curve: 1.4
      wall_m: 0.004
      base_m: 0.005
      wall_bands: 1
    handles:
      - shape: straight
        azimuth_deg: 0
        z_low_m: 0.033
        reach_m: 0.19
        rise_deg: 12
        width_m: 0.024
        thickness_m: 0.012

  - name: mug
    description: "11 oz mug, ceramic, one loop handle"
    source: "standard 11 oz (325 ml) mug, 82 mm x 95 mm (the common sublimation-blank size); loop
      handle 56 mm tall standing out 32 mm: typical; 0.34 kg typical ceramic"
    mass_kg: 0.34
    body: *mug_body
    handles:
      - shape: loop
        azimuth_deg: 0
        z_low_m: 0.02
        z_high_m: 0.076
        reach_m: 0.032
        width_m: 0.012
        thickness_m: 0.009

  - name: pitcher
    description: "jug, 1.5 l, glass, one loop handle (no spout)"
    source: "1.5 l jug: 110 mm base narrowing to 96 mm at the rim, 200 mm tall; loop handle 120 mm
      tall standing out 45 mm: typical of such jugs; 0.8 kg typical for glass"
    mass_kg: 0.8
    body:
      bottom_radius_m: 0.055
      top_radius_m: 0.048
      wall_height_m: 0.198
      curve: 1.0
      wall_m: 0.004
      base_m: 0.008
      wall_bands: 3
    handles:
      - shape: loop
        azimuth_deg: 0
        z_low_m: 0.05
        z_high_m: 0.17
        reach_m: 0.045
        width_m: 0.016
        thickness_m: 0.01

  - name: plate
    description: "dinner plate, 26.7 cm (10.5 in), ceramic"
    source: "standard 10.5 in (267 mm) dinner plate; 170 mm flat well, 24 mm tall, 5 mm thick:
      typical; 0.6 kg typical ceramic"
    mass_kg: 0.6
    body:
      bottom_radius_m: 0.085
      top_radius_m: 0.1335
      wall_height_m: 0.0215
      curve: 1.6
      wall_m: 0.005
      base_m: 0.005
      wall_bands: 1

  - name: saucepan
    description: "saucepan, 16 cm, 1.6 l, stainless steel, one long handle (no lid)"
    source: "nominal 16 cm saucepan (diameter as sold, about 1.6 l); 85 mm tall; 180 mm handle
      rising 15 degrees: typical; 0.8 kg typical for stainless steel"
    mass_kg: 0.8
    body:
      bottom_radius_m: 0.08
      top_radius_m: 0.08
      wall_height_m: 0.083
      curve: 1.0
      wall_m: 0.004
      base_m: 0.006
      wall_bands: 2
    handles:
      - shape: straight
        azimuth_deg: 0
        z_low_m: 0.068
        reach_m: 0.18
        rise_deg: 15
        width_m: 0.022
        thickness_m: 0.012
