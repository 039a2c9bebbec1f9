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
# usable_grasps of a stable pose: the grasps whose open gripper, at the grasp and along
# the last 10 cm of its approach, stays clear of the table while the object rests in that pose.
format_version: 2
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
  - quaternion_PO_wxyz: [0.694506, 0.637092, 0.334329, 0.000000]
    z_m: 0.05493
    probability: 0.5404
    usable_grasps: [g00, g04, g08, g12, g15]
  - quaternion_PO_wxyz: [0.694506, -0.637092, 0.334329, 0.000000]
    z_m: 0.05493
    probability: 0.2221
    usable_grasps: [g03, g05, g09, g10, g12, g17, g18]
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.1258
    usable_grasps: [g00, g02, g03, g04, g05, g07, g08, g09, g10, g11, g12, g13, g14, g15, g16, g17, g18, g19, g20, g21, g22, g23]
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.19993
    probability: 0.1117
    usable_grasps: [g01, g06, g11, g20, g23]
grasps:
  - name: g00
    position_OG_m: [0.01270, 0.04518, 0.17079]
    quaternion_OG_wxyz: [0.699585, 0.127467, 0.695523, -0.102866]
    opening_m: 0.0240
  - name: g01
    position_OG_m: [0.09406, -0.00005, 0.10601]
    quaternion_OG_wxyz: [0.293947, -0.597861, -0.704350, -0.245048]
    opening_m: 0.0299
  - name: g02
    position_OG_m: [0.08968, 0.00753, 0.08505]
    quaternion_OG_wxyz: [0.651352, 0.110697, 0.397746, -0.636620]
    opening_m: 0.0297
  - name: g03
    position_OG_m: [-0.00745, -0.04574, 0.20342]
    quaternion_OG_wxyz: [0.143816, -0.374860, 0.078399, 0.912497]
    opening_m: 0.0240
  - name: g04
    position_OG_m: [-0.04418, 0.00027, 0.20649]
    quaternion_OG_wxyz: [0.670469, 0.134606, 0.379156, -0.623373]
    opening_m: 0.0239
  - name: g05
    position_OG_m: [0.04055, -0.02176, 0.19543]
    quaternion_OG_wxyz: [0.788001, -0.215884, 0.316324, 0.482066]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.09296, 0.01034, 0.13086]
    quaternion_OG_wxyz: [0.535421, -0.189013, -0.361719, -0.739431]
    opening_m: 0.0293
  - name: g07
    position_OG_m: [0.09268, -0.00918, 0.08505]
    quaternion_OG_wxyz: [0.179326, 0.528433, 0.741824, -0.371884]
    opening_m: 0.0297
  - name: g08
    position_OG_m: [0.04469, 0.01066, 0.19769]
    quaternion_OG_wxyz: [0.718338, 0.255325, 0.285439, -0.580796]
    opening_m: 0.0240
  - name: g09
    position_OG_m: [-0.03593, 0.02880, 0.19505]
    quaternion_OG_wxyz: [0.143075, 0.838613, 0.387378, -0.355241]
    opening_m: 0.0240
  - name: g10
    position_OG_m: [-0.01558, -0.04330, 0.19494]
    quaternion_OG_wxyz: [0.046257, -0.910299, 0.157129, 0.380167]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.08184, -0.01185, 0.14792]
    quaternion_OG_wxyz: [0.210685, 0.743278, 0.610874, 0.173155]
    opening_m: 0.0298
  - name: g12
    position_OG_m: [-0.04596, -0.01016, 0.16522]
    quaternion_OG_wxyz: [0.438877, -0.538607, 0.458151, 0.554425]
    opening_m: 0.0240
  - name: g13
    position_OG_m: [-0.00791, 0.04315, 0.20576]
    quaternion_OG_wxyz: [0.093067, 0.351197, 0.196312, -0.910747]
    opening_m: 0.0241
  - name: g14
    position_OG_m: [0.04163, 0.02000, 0.20309]
    quaternion_OG_wxyz: [0.345123, 0.441396, 0.811482, -0.166002]
    opening_m: 0.0240
  - name: g15
    position_OG_m: [0.01384, 0.04402, 0.20639]
    quaternion_OG_wxyz: [0.901137, 0.102748, 0.368930, -0.203188]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [0.03368, -0.03241, 0.20474]
    quaternion_OG_wxyz: [0.370877, -0.274603, 0.882002, 0.095483]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [0.03480, -0.03179, 0.16338]
    quaternion_OG_wxyz: [0.649123, -0.303138, 0.638833, 0.280427]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [-0.04087, -0.01637, 0.20649]
    quaternion_OG_wxyz: [0.205990, 0.535972, 0.742197, -0.345610]
    opening_m: 0.0239
  - name: g19
    position_OG_m: [0.08740, 0.01133, 0.14686]
    quaternion_OG_wxyz: [0.634374, 0.389204, 0.122826, -0.656509]
    opening_m: 0.0293
  - name: g20
    position_OG_m: [0.09389, -0.00205, 0.11575]
    quaternion_OG_wxyz: [0.762832, 0.028997, -0.024536, -0.645480]
    opening_m: 0.0294
  - name: g21
    position_OG_m: [0.00857, -0.04507, 0.19768]
    quaternion_OG_wxyz: [0.706220, -0.172504, 0.685742, -0.035407]
    opening_m: 0.0241
  - name: g22
    position_OG_m: [0.04576, -0.00108, 0.20275]
    quaternion_OG_wxyz: [0.524534, -0.492397, 0.507489, 0.474199]
    opening_m: 0.0240
  - name: g23
    position_OG_m: [0.08417, -0.00008, 0.14792]
    quaternion_OG_wxyz: [0.610874, 0.173155, -0.210685, -0.743278]
    opening_m: 0.0298
