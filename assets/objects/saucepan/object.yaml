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
name: saucepan
description: "saucepan, 16 cm, 1.6 l, stainless steel, one long handle (no lid)"
source: "nominal 16 cm saucepan (diameter as sold, about 1.6 l); 85 mm tall; 180 mm handle rising 15 degrees: typical; 0.8 kg typical for stainless steel"
extent_m: [0.3334, 0.1600, 0.1204]
mass_kg: 0.800
com_O_m: [0.01906, 0.00000, 0.03395]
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
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
  - label: 1
    type: none
stable_poses:
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.3940
    usable_grasps: [g00, g01, g02, g03, g04, g05, g06, g07, g08, g09, g10, g11, g12, g13, g14, g15, g16, g17, g18, g19, g20, g21, g22, g23]
  - quaternion_PO_wxyz: [0.053695, 0.065309, -0.996419, 0.000000]
    z_m: 0.09290
    probability: 0.2467
    usable_grasps: []
  - quaternion_PO_wxyz: [0.707107, -0.679723, 0.194877, 0.000000]
    z_m: 0.07999
    probability: 0.1698
    usable_grasps: [g02, g04, g07, g09, g11, g14, g15, g17, g18, g20, g21, g23]
  - quaternion_PO_wxyz: [0.707107, 0.679723, 0.194877, 0.000000]
    z_m: 0.07999
    probability: 0.1698
    usable_grasps: [g00, g03, g05, g07, g08, g10, g12, g13, g14, g18, g19, g21, g22]
  - quaternion_PO_wxyz: [0.707107, 0.046247, -0.705593, 0.000000]
    z_m: 0.07983
    probability: 0.0197
    usable_grasps: [g01, g02, g03, g04, g06, g08, g10, g11, g12, g13, g16, g17, g19, g20, g22, g23]
grasps:
  - name: g00
    position_OG_m: [0.03752, 0.06854, 0.08910]
    quaternion_OG_wxyz: [0.884098, 0.111087, 0.366205, -0.268188]
    opening_m: 0.0240
  - name: g01
    position_OG_m: [0.24587, -0.00271, 0.11282]
    quaternion_OG_wxyz: [0.300793, -0.409427, -0.694141, 0.509963]
    opening_m: 0.0313
  - name: g02
    position_OG_m: [-0.02821, -0.07538, 0.09114]
    quaternion_OG_wxyz: [0.256550, -0.396839, -0.031044, 0.880760]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [0.19098, -0.00258, 0.09719]
    quaternion_OG_wxyz: [0.692475, -0.499018, 0.304608, -0.422697]
    opening_m: 0.0314
  - name: g04
    position_OG_m: [0.09674, 0.00116, 0.06993]
    quaternion_OG_wxyz: [0.371137, -0.544177, -0.538497, 0.525499]
    opening_m: 0.0318
  - name: g05
    position_OG_m: [-0.07722, 0.01188, 0.09111]
    quaternion_OG_wxyz: [0.279307, -0.631557, 0.674306, 0.261599]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.05974, -0.04641, 0.09164]
    quaternion_OG_wxyz: [0.395270, -0.423448, 0.813786, 0.046972]
    opening_m: 0.0239
  - name: g07
    position_OG_m: [-0.05057, 0.05982, 0.08595]
    quaternion_OG_wxyz: [0.111087, 0.884098, 0.268188, -0.366205]
    opening_m: 0.0240
  - name: g08
    position_OG_m: [-0.00514, 0.07766, 0.08170]
    quaternion_OG_wxyz: [0.030228, 0.382479, 0.012521, -0.923385]
    opening_m: 0.0240
  - name: g09
    position_OG_m: [0.02162, -0.07486, 0.09117]
    quaternion_OG_wxyz: [0.911540, -0.062337, 0.377572, 0.150496]
    opening_m: 0.0240
  - name: g10
    position_OG_m: [0.11816, 0.00364, 0.07513]
    quaternion_OG_wxyz: [0.413992, -0.302211, 0.506266, -0.693523]
    opening_m: 0.0311
  - name: g11
    position_OG_m: [0.18335, -0.00214, 0.09517]
    quaternion_OG_wxyz: [0.692003, 0.495194, 0.305681, 0.427170]
    opening_m: 0.0315
  - name: g12
    position_OG_m: [0.21772, 0.00545, 0.10594]
    quaternion_OG_wxyz: [0.275912, -0.061801, 0.704401, -0.651055]
    opening_m: 0.0319
  - name: g13
    position_OG_m: [0.07252, 0.02850, 0.04835]
    quaternion_OG_wxyz: [0.574769, 0.411874, 0.574769, -0.411874]
    opening_m: 0.0240
  - name: g14
    position_OG_m: [-0.05412, -0.05607, 0.08282]
    quaternion_OG_wxyz: [0.864664, 0.134800, 0.358156, -0.325437]
    opening_m: 0.0240
  - name: g15
    position_OG_m: [-0.07748, -0.00793, 0.08129]
    quaternion_OG_wxyz: [0.631557, -0.279307, 0.261599, 0.674306]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [0.05684, 0.05368, 0.09144]
    quaternion_OG_wxyz: [0.325437, -0.358156, 0.134800, 0.864664]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [-0.00305, -0.07780, 0.04744]
    quaternion_OG_wxyz: [0.023136, -0.706728, 0.023136, 0.706728]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [-0.06782, 0.03845, 0.04756]
    quaternion_OG_wxyz: [0.600477, -0.373400, 0.600477, 0.373400]
    opening_m: 0.0240
  - name: g19
    position_OG_m: [0.07403, 0.03128, 0.09168]
    quaternion_OG_wxyz: [0.715538, 0.123183, 0.378511, -0.574073]
    opening_m: 0.0239
  - name: g20
    position_OG_m: [0.07126, -0.03221, 0.09064]
    quaternion_OG_wxyz: [0.222905, 0.750972, 0.538139, -0.311063]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [-0.06945, -0.03514, 0.05733]
    quaternion_OG_wxyz: [0.373400, -0.600477, 0.373400, 0.600477]
    opening_m: 0.0240
  - name: g22
    position_OG_m: [0.01701, 0.07597, 0.05735]
    quaternion_OG_wxyz: [0.069309, -0.703702, 0.069309, 0.703702]
    opening_m: 0.0240
  - name: g23
    position_OG_m: [0.06109, -0.04839, 0.05588]
    quaternion_OG_wxyz: [0.644078, -0.291828, 0.644078, 0.291828]
    opening_m: 0.0240
