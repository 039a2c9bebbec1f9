# vantage object database entry. Written by `vantage objects generate|import`; do not
# edit by hand (regenerate instead).
# Frame O: z up when resting on its base, origin at the centre of the resting face, m.
# template.pcd: points x y z, outward normals normal_x normal_y normal_z, and label:
#   label 0 = body of revolution: its points are invariant under the motion given in
#             `symmetry` (so if only these are seen, the rotation about axis_O is
#             undetermined);
#   label 1 = asymmetric part (a handle): type none, it pins the pose down.
# Stable pose on a table (top z = h): X_WO = ToIsometry(planar, h) * [R_PO, (0, 0, z_m)].
# Grasps: X_OG of the PR2 gripper tool frame G (+x approach, y closing), opening in m.
format_version: 1
name: pitcher
description: "jug, 1.5 l, glass, one loop handle (no spout)"
source: "1.5 l jug: 110 mm base narrowing to 96 mm at the rim, 200 mm tall; loop handle 120 mm tall standing out 45 mm: typical of such jugs; 0.8 kg typical for glass"
extent_m: [0.1541, 0.1100, 0.1999]
mass_kg: 0.800
com_O_m: [0.00479, 0.00000, 0.07994]
mesh: mesh.obj
decomposition:
  - convex/piece_00.obj
  - convex/piece_01.obj
  - convex/piece_02.obj
  - convex/piece_03.obj
  - convex/piece_04.obj
  - convex/piece_05.obj
  - convex/piece_06.obj
  - convex/piece_07.obj
  - convex/piece_08.obj
  - convex/piece_09.obj
  - convex/piece_10.obj
  - convex/piece_11.obj
  - convex/piece_12.obj
  - convex/piece_13.obj
  - convex/piece_14.obj
  - convex/piece_15.obj
  - convex/piece_16.obj
  - convex/piece_17.obj
  - convex/piece_18.obj
  - convex/piece_19.obj
  - convex/piece_20.obj
  - convex/piece_21.obj
  - convex/piece_22.obj
  - convex/piece_23.obj
  - convex/piece_24.obj
  - convex/piece_25.obj
  - convex/piece_26.obj
  - convex/piece_27.obj
  - convex/piece_28.obj
  - convex/piece_29.obj
  - convex/piece_30.obj
  - convex/piece_31.obj
  - convex/piece_32.obj
  - convex/piece_33.obj
  - convex/piece_34.obj
  - convex/piece_35.obj
  - convex/piece_36.obj
  - convex/piece_37.obj
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
  - label: 1
    type: none
stable_poses:
  - quaternion_PO_wxyz: [0.694530, 0.231264, -0.681282, 0.000000]
    z_m: 0.05485
    probability: 0.4074
  - quaternion_PO_wxyz: [0.694530, -0.231264, -0.681282, 0.000000]
    z_m: 0.05485
    probability: 0.4021
  - quaternion_PO_wxyz: [0.694513, 0.637093, 0.334312, 0.000000]
    z_m: 0.05492
    probability: 0.1030
  - quaternion_PO_wxyz: [0.694513, -0.637093, 0.334312, 0.000000]
    z_m: 0.05492
    probability: 0.0423
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.0240
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.19993
    probability: 0.0213
grasps:
  - name: g00
    position_OG_m: [0.04406, -0.01350, 0.19338]
    quaternion_OG_wxyz: [0.581942, -0.421943, 0.567418, 0.401676]
    opening_m: 0.0240
  - name: g01
    position_OG_m: [0.09593, -0.01031, 0.10729]
    quaternion_OG_wxyz: [0.269255, -0.585250, -0.714154, -0.273804]
    opening_m: 0.0294
  - name: g02
    position_OG_m: [0.09079, 0.01429, 0.13886]
    quaternion_OG_wxyz: [0.633089, 0.108343, -0.129287, -0.755477]
    opening_m: 0.0293
  - name: g03
    position_OG_m: [-0.04038, 0.02635, 0.20620]
    quaternion_OG_wxyz: [0.377913, -0.521403, 0.756771, 0.112330]
    opening_m: 0.0240
  - name: g04
    position_OG_m: [-0.03636, -0.02411, 0.20653]
    quaternion_OG_wxyz: [0.249338, 0.434511, 0.805806, -0.315766]
    opening_m: 0.0239
  - name: g05
    position_OG_m: [0.09268, -0.00918, 0.08505]
    quaternion_OG_wxyz: [0.179326, 0.528433, 0.741824, -0.371884]
    opening_m: 0.0297
  - name: g06
    position_OG_m: [-0.00023, -0.04429, 0.20579]
    quaternion_OG_wxyz: [0.914884, -0.172922, 0.363285, 0.033302]
    opening_m: 0.0241
  - name: g07
    position_OG_m: [0.02906, 0.03652, 0.20639]
    quaternion_OG_wxyz: [0.376327, 0.216329, 0.898073, -0.071022]
    opening_m: 0.0240
  - name: g08
    position_OG_m: [-0.01468, 0.04461, 0.16782]
    quaternion_OG_wxyz: [0.695523, -0.102866, 0.699585, 0.127467]
    opening_m: 0.0240
  - name: g09
    position_OG_m: [0.08184, -0.01185, 0.14792]
    quaternion_OG_wxyz: [0.210685, 0.743278, 0.610874, 0.173155]
    opening_m: 0.0298
  - name: g10
    position_OG_m: [0.09153, 0.00920, 0.09324]
    quaternion_OG_wxyz: [0.149150, -0.667480, 0.628700, 0.370083]
    opening_m: 0.0299
  - name: g11
    position_OG_m: [0.01641, -0.04098, 0.20579]
    quaternion_OG_wxyz: [0.390040, -0.145823, 0.903802, -0.098726]
    opening_m: 0.0241
  - name: g12
    position_OG_m: [-0.03454, -0.03207, 0.16367]
    quaternion_OG_wxyz: [0.638833, 0.280427, 0.649123, -0.303138]
    opening_m: 0.0240
  - name: g13
    position_OG_m: [0.09576, 0.01000, 0.11444]
    quaternion_OG_wxyz: [0.571029, -0.243947, -0.302354, -0.723186]
    opening_m: 0.0295
  - name: g14
    position_OG_m: [0.04605, 0.00228, 0.20617]
    quaternion_OG_wxyz: [0.306106, 0.591227, 0.709777, -0.230143]
    opening_m: 0.0240
  - name: g15
    position_OG_m: [-0.04233, -0.01760, 0.19841]
    quaternion_OG_wxyz: [0.746099, 0.083965, 0.393482, -0.530526]
    opening_m: 0.0239
  - name: g16
    position_OG_m: [-0.04657, -0.00034, 0.20625]
    quaternion_OG_wxyz: [0.230143, 0.709777, 0.591227, -0.306106]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [-0.00791, 0.04315, 0.20576]
    quaternion_OG_wxyz: [0.093067, 0.351197, 0.196312, -0.910747]
    opening_m: 0.0241
  - name: g18
    position_OG_m: [0.09466, -0.01053, 0.12421]
    quaternion_OG_wxyz: [0.314591, 0.607443, 0.695375, -0.220225]
    opening_m: 0.0294
  - name: g19
    position_OG_m: [0.03638, 0.02991, 0.16468]
    quaternion_OG_wxyz: [0.303138, -0.649123, 0.280427, 0.638833]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [-0.04397, 0.01269, 0.20318]
    quaternion_OG_wxyz: [0.401676, 0.567418, 0.421943, -0.581942]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [0.09391, 0.00089, 0.10590]
    quaternion_OG_wxyz: [0.646128, 0.002033, 0.002401, 0.763223]
    opening_m: 0.0298
  - name: g22
    position_OG_m: [0.08417, -0.00008, 0.14792]
    quaternion_OG_wxyz: [0.039124, -0.620436, -0.645000, -0.444414]
    opening_m: 0.0298
  - name: g23
    position_OG_m: [0.09193, 0.01272, 0.10590]
    quaternion_OG_wxyz: [0.002401, 0.763223, -0.646128, -0.002033]
    opening_m: 0.0298
