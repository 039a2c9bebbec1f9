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
    probability: 0.2954
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.13000
    probability: 0.1995
  - quaternion_PO_wxyz: [0.707107, -0.546660, -0.448512, 0.000000]
    z_m: 0.09995
    probability: 0.1255
  - quaternion_PO_wxyz: [0.707107, -0.546660, 0.448512, 0.000000]
    z_m: 0.09995
    probability: 0.1243
  - quaternion_PO_wxyz: [0.707107, -0.669581, -0.227292, 0.000000]
    z_m: 0.09979
    probability: 0.0662
  - quaternion_PO_wxyz: [0.707107, -0.634185, 0.312745, 0.000000]
    z_m: 0.09979
    probability: 0.0439
  - quaternion_PO_wxyz: [0.707107, 0.705593, -0.046247, 0.000000]
    z_m: 0.09979
    probability: 0.0659
  - quaternion_PO_wxyz: [0.788293, -0.120039, -0.603478, 0.000000]
    z_m: 0.09680
    probability: 0.0388
  - quaternion_PO_wxyz: [0.788293, 0.120039, -0.603478, 0.000000]
    z_m: 0.09680
    probability: 0.0405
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
    position_OG_m: [-0.09856, 0.00579, 0.13511]
    quaternion_OG_wxyz: [0.242772, 0.714169, 0.586103, -0.295818]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [0.09495, -0.01211, 0.13611]
    quaternion_OG_wxyz: [0.702637, -0.347206, 0.194660, 0.589793]
    opening_m: 0.0240
  - name: g04
    position_OG_m: [-0.07684, -0.06070, 0.13639]
    quaternion_OG_wxyz: [0.841528, 0.157936, 0.348572, -0.381292]
    opening_m: 0.0240
  - name: g05
    position_OG_m: [-0.06731, 0.07156, 0.13393]
    quaternion_OG_wxyz: [0.348572, -0.381292, 0.841528, 0.157936]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.08560, 0.04751, 0.13568]
    quaternion_OG_wxyz: [0.784561, 0.202083, 0.324976, -0.487871]
    opening_m: 0.0240
  - name: g07
    position_OG_m: [0.07902, -0.05821, 0.13069]
    quaternion_OG_wxyz: [0.381292, 0.348572, 0.157936, -0.841528]
    opening_m: 0.0240
  - name: g08
    position_OG_m: [0.04115, -0.08746, 0.13580]
    quaternion_OG_wxyz: [0.891035, -0.225304, 0.328151, 0.218201]
    opening_m: 0.0241
  - name: g09
    position_OG_m: [0.06552, 0.06957, 0.13638]
    quaternion_OG_wxyz: [0.369317, -0.397496, 0.021020, 0.839738]
    opening_m: 0.0239
  - name: g10
    position_OG_m: [-0.03713, 0.09067, 0.13584]
    quaternion_OG_wxyz: [0.062337, 0.911540, 0.150496, -0.377572]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [-0.04889, -0.08492, 0.09878]
    quaternion_OG_wxyz: [0.676659, 0.205262, 0.676659, -0.205262]
    opening_m: 0.0240
  - name: g12
    position_OG_m: [-0.08453, 0.04951, 0.09584]
    quaternion_OG_wxyz: [0.623613, -0.333328, 0.623613, 0.333328]
    opening_m: 0.0240
  - name: g13
    position_OG_m: [-0.07134, -0.06696, 0.13454]
    quaternion_OG_wxyz: [0.348572, 0.381292, 0.841528, -0.157936]
    opening_m: 0.0240
  - name: g14
    position_OG_m: [0.11109, 0.00807, 0.10825]
    quaternion_OG_wxyz: [0.424531, -0.493219, 0.506690, 0.565485]
    opening_m: 0.0516
  - name: g15
    position_OG_m: [0.03275, -0.09215, 0.09259]
    quaternion_OG_wxyz: [0.697662, -0.115184, 0.697662, 0.115184]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [-0.09853, 0.00813, 0.13539]
    quaternion_OG_wxyz: [0.261599, -0.674306, 0.631557, 0.279307]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [0.00546, 0.09836, 0.13574]
    quaternion_OG_wxyz: [0.382479, -0.030228, 0.923385, 0.012521]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [0.03766, 0.09046, 0.12778]
    quaternion_OG_wxyz: [0.899745, 0.086898, 0.372687, -0.209791]
    opening_m: 0.0240
  - name: g19
    position_OG_m: [-0.02810, -0.09183, 0.13606]
    quaternion_OG_wxyz: [0.906711, -0.082576, 0.389392, -0.139393]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.08454, -0.04950, 0.10271]
    quaternion_OG_wxyz: [0.333328, 0.623613, 0.333328, -0.623613]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [-0.10996, -0.01575, 0.12058]
    quaternion_OG_wxyz: [0.448584, -0.546601, 0.448584, 0.546601]
    opening_m: 0.0503
  - name: g22
    position_OG_m: [0.08058, 0.05543, 0.10797]
    quaternion_OG_wxyz: [0.333328, -0.623613, 0.333328, 0.623613]
    opening_m: 0.0240
  - name: g23
    position_OG_m: [-0.07291, 0.06518, 0.12545]
    quaternion_OG_wxyz: [0.841528, -0.157936, 0.348572, 0.381292]
    opening_m: 0.0240
