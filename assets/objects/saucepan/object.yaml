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
    probability: 0.5159
  - quaternion_PO_wxyz: [0.707107, -0.679723, 0.194877, 0.000000]
    z_m: 0.07999
    probability: 0.2288
  - quaternion_PO_wxyz: [0.707107, 0.679723, 0.194877, 0.000000]
    z_m: 0.07999
    probability: 0.2288
  - quaternion_PO_wxyz: [0.707107, 0.046247, -0.705593, 0.000000]
    z_m: 0.07983
    probability: 0.0265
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
    position_OG_m: [0.11907, -0.00860, 0.07392]
    quaternion_OG_wxyz: [0.576208, 0.544602, 0.309321, 0.525084]
    opening_m: 0.0313
  - name: g05
    position_OG_m: [-0.07722, 0.01188, 0.09111]
    quaternion_OG_wxyz: [0.279307, -0.631557, 0.674306, 0.261599]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.05974, -0.04641, 0.09164]
    quaternion_OG_wxyz: [0.395270, -0.423448, 0.813786, 0.046972]
    opening_m: 0.0239
  - name: g07
    position_OG_m: [-0.05285, 0.05718, 0.07763]
    quaternion_OG_wxyz: [0.134800, 0.864664, 0.325437, -0.358156]
    opening_m: 0.0240
  - name: g08
    position_OG_m: [0.06947, 0.03214, 0.09083]
    quaternion_OG_wxyz: [0.475766, -0.391351, 0.072724, 0.784348]
    opening_m: 0.0241
  - name: g09
    position_OG_m: [0.11899, 0.01071, 0.07369]
    quaternion_OG_wxyz: [0.295073, 0.393478, -0.696585, -0.522376]
    opening_m: 0.0319
  - name: g10
    position_OG_m: [-0.00514, 0.07766, 0.08170]
    quaternion_OG_wxyz: [0.030228, 0.382479, 0.012521, -0.923385]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.02162, -0.07486, 0.09117]
    quaternion_OG_wxyz: [0.911540, -0.062337, 0.377572, 0.150496]
    opening_m: 0.0240
  - name: g12
    position_OG_m: [-0.05874, -0.05508, 0.09152]
    quaternion_OG_wxyz: [0.246284, -0.874856, 0.276010, 0.312712]
    opening_m: 0.0239
  - name: g13
    position_OG_m: [-0.07693, -0.01640, 0.08978]
    quaternion_OG_wxyz: [0.631557, -0.279307, 0.261599, 0.674306]
    opening_m: 0.0240
  - name: g14
    position_OG_m: [0.24405, 0.00012, 0.11243]
    quaternion_OG_wxyz: [0.300793, 0.409427, -0.694141, -0.509963]
    opening_m: 0.0319
  - name: g15
    position_OG_m: [0.20529, -0.00418, 0.10168]
    quaternion_OG_wxyz: [0.693186, 0.504065, 0.302988, 0.416666]
    opening_m: 0.0309
  - name: g16
    position_OG_m: [-0.00305, -0.07780, 0.04744]
    quaternion_OG_wxyz: [0.023136, -0.706728, 0.023136, 0.706728]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [0.07708, 0.02291, 0.09101]
    quaternion_OG_wxyz: [0.676460, 0.147675, 0.369644, -0.619643]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [0.16658, -0.00694, 0.08840]
    quaternion_OG_wxyz: [0.429569, 0.306210, 0.493114, 0.691769]
    opening_m: 0.0310
  - name: g19
    position_OG_m: [0.05082, 0.05896, 0.04721]
    quaternion_OG_wxyz: [0.249078, -0.661785, 0.249078, 0.661785]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.07025, -0.03352, 0.05219]
    quaternion_OG_wxyz: [0.373400, 0.600477, 0.373400, -0.600477]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [-0.07739, -0.00933, 0.04736]
    quaternion_OG_wxyz: [0.483373, -0.516092, 0.483373, 0.516092]
    opening_m: 0.0240
  - name: g22
    position_OG_m: [-0.02838, 0.07256, 0.05140]
    quaternion_OG_wxyz: [0.115184, 0.697662, 0.115184, -0.697662]
    opening_m: 0.0240
  - name: g23
    position_OG_m: [0.01849, -0.07679, 0.09004]
    quaternion_OG_wxyz: [0.030228, 0.382479, 0.012521, -0.923385]
    opening_m: 0.0240
