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
name: cooking_pot
description: "stock pot, 20 cm, 4 l, stainless steel, two side handles (no lid)"
source: "nominal 20 cm stock pot (inner diameter as sold, about 4 l); 130 mm tall; side handles 70 mm apart standing out 35 mm: typical of such pots; 1.3 kg typical"
extent_m: [0.2555, 0.2000, 0.1300]
mass_kg: 1.300
com_O_m: [0.00000, 0.00000, 0.04484]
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
  - convex/piece_38.obj
  - convex/piece_39.obj
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
  - label: 1
    type: n-fold
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
    order: 2
stable_poses:
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.4405
    usable_grasps: [g00, g01, g02, g03, g04, g05, g06, g07, g08, g09, g10, g11, g12, g13, g14, g15, g16, g17, g18, g19, g20, g21, g22, g23]
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.13000
    probability: 0.2971
    usable_grasps: []
  - quaternion_PO_wxyz: [0.707107, -0.669581, -0.227292, 0.000000]
    z_m: 0.09979
    probability: 0.0987
    usable_grasps: [g01, g03, g05, g07, g08, g11, g13, g14, g15, g18, g20, g21, g22]
  - quaternion_PO_wxyz: [0.707107, 0.705593, -0.046247, 0.000000]
    z_m: 0.09979
    probability: 0.0983
    usable_grasps: [g00, g02, g04, g07, g10, g12, g14, g16, g17, g19, g20, g23]
  - quaternion_PO_wxyz: [0.707107, -0.634185, 0.312745, 0.000000]
    z_m: 0.09979
    probability: 0.0655
    usable_grasps: [g01, g03, g05, g06, g08, g09, g13, g15, g16, g18, g21, g22, g23]
grasps:
  - name: g00
    position_OG_m: [0.01784, 0.09616, 0.10063]
    quaternion_OG_wxyz: [0.069309, -0.703702, 0.069309, 0.703702]
    opening_m: 0.0240
  - name: g01
    position_OG_m: [-0.01145, -0.09514, 0.13606]
    quaternion_OG_wxyz: [0.365800, 0.040176, 0.916483, -0.156956]
    opening_m: 0.0240
  - name: g02
    position_OG_m: [-0.09853, 0.00813, 0.13539]
    quaternion_OG_wxyz: [0.261599, -0.674306, 0.631557, 0.279307]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [0.09495, -0.01211, 0.13611]
    quaternion_OG_wxyz: [0.702637, -0.347206, 0.194660, 0.589793]
    opening_m: 0.0240
  - name: g04
    position_OG_m: [0.08560, 0.04751, 0.13568]
    quaternion_OG_wxyz: [0.784561, 0.202083, 0.324976, -0.487871]
    opening_m: 0.0240
  - name: g05
    position_OG_m: [-0.08580, -0.04711, 0.13542]
    quaternion_OG_wxyz: [0.324976, 0.487871, 0.784561, -0.202083]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [-0.07815, 0.05921, 0.12584]
    quaternion_OG_wxyz: [0.841528, -0.157936, 0.348572, 0.381292]
    opening_m: 0.0240
  - name: g07
    position_OG_m: [0.07902, -0.05821, 0.13069]
    quaternion_OG_wxyz: [0.381292, 0.348572, 0.157936, -0.841528]
    opening_m: 0.0240
  - name: g08
    position_OG_m: [0.03948, -0.08957, 0.12689]
    quaternion_OG_wxyz: [0.899745, -0.086898, 0.372687, 0.209791]
    opening_m: 0.0240
  - name: g09
    position_OG_m: [-0.05870, -0.07839, 0.12467]
    quaternion_OG_wxyz: [0.884098, 0.111087, 0.366205, -0.268188]
    opening_m: 0.0240
  - name: g10
    position_OG_m: [-0.05028, 0.08401, 0.12978]
    quaternion_OG_wxyz: [0.268188, 0.366205, 0.111087, -0.884098]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.06552, 0.06957, 0.13638]
    quaternion_OG_wxyz: [0.369317, -0.397496, 0.021020, 0.839738]
    opening_m: 0.0239
  - name: g12
    position_OG_m: [-0.01840, 0.09679, 0.13141]
    quaternion_OG_wxyz: [0.012521, 0.923385, 0.030228, -0.382479]
    opening_m: 0.0240
  - name: g13
    position_OG_m: [0.00574, -0.09762, 0.09387]
    quaternion_OG_wxyz: [0.706728, -0.023136, 0.706728, 0.023136]
    opening_m: 0.0240
  - name: g14
    position_OG_m: [0.11109, 0.00807, 0.10825]
    quaternion_OG_wxyz: [0.424531, -0.493219, 0.506690, 0.565485]
    opening_m: 0.0516
  - name: g15
    position_OG_m: [-0.07880, -0.05808, 0.09260]
    quaternion_OG_wxyz: [0.623613, 0.333328, 0.623613, -0.333328]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [-0.06260, 0.07517, 0.09355]
    quaternion_OG_wxyz: [0.661785, -0.249078, 0.661785, 0.249078]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [0.04463, 0.08779, 0.13100]
    quaternion_OG_wxyz: [0.111087, -0.884098, 0.268188, 0.366205]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [0.07719, -0.06029, 0.09501]
    quaternion_OG_wxyz: [0.291828, 0.644078, 0.291828, -0.644078]
    opening_m: 0.0240
  - name: g19
    position_OG_m: [-0.00147, 0.09790, 0.13141]
    quaternion_OG_wxyz: [0.030228, 0.382479, 0.012521, -0.923385]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.07669, 0.06086, 0.10212]
    quaternion_OG_wxyz: [0.644078, 0.291828, 0.644078, -0.291828]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [-0.00929, -0.09739, 0.12908]
    quaternion_OG_wxyz: [0.012521, -0.923385, 0.030228, 0.382479]
    opening_m: 0.0240
  - name: g22
    position_OG_m: [-0.05104, -0.08350, 0.12379]
    quaternion_OG_wxyz: [0.366205, 0.268188, 0.884098, -0.111087]
    opening_m: 0.0240
  - name: g23
    position_OG_m: [-0.09117, 0.03566, 0.13595]
    quaternion_OG_wxyz: [0.411874, 0.574769, 0.411874, -0.574769]
    opening_m: 0.0240
