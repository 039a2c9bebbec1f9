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
name: cup
description: "handleless cup (tumbler) with the mug's body"
source: "the 11 oz mug's body (82 mm x 95 mm, the standard sublimation-blank size) without a handle, so that cup and mug agree until the handle shows; 0.30 kg typical ceramic"
extent_m: [0.0820, 0.0820, 0.0950]
mass_kg: 0.300
com_O_m: [0.00000, 0.00000, 0.03652]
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
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
stable_poses:
  - quaternion_PO_wxyz: [0.707107, 0.046247, -0.705593, 0.000000]
    z_m: 0.04091
    probability: 0.7451
    usable_grasps: [g02, g06, g11, g13, g14, g21, g23]
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.1670
    usable_grasps: [g01, g02, g05, g06, g07, g09, g10, g11, g12, g13, g15, g18, g19, g20, g21, g22]
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.09500
    probability: 0.0879
    usable_grasps: [g00, g03, g04, g07, g08, g14, g16, g17, g19, g20, g23]
grasps:
  - name: g00
    position_OG_m: [0.00735, 0.01099, 0.01755]
    quaternion_OG_wxyz: [0.471397, 0.000000, 0.000000, -0.881921]
    opening_m: 0.0900
  - name: g01
    position_OG_m: [-0.00621, -0.00929, 0.08701]
    quaternion_OG_wxyz: [0.000000, 0.881921, 0.471397, 0.000000]
    opening_m: 0.0900
  - name: g02
    position_OG_m: [0.03779, 0.00206, 0.10114]
    quaternion_OG_wxyz: [0.369644, -0.619643, 0.676460, 0.147675]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [-0.01444, 0.00095, 0.00251]
    quaternion_OG_wxyz: [0.999465, 0.000000, 0.000000, -0.032719]
    opening_m: 0.0900
  - name: g04
    position_OG_m: [0.00609, -0.01234, 0.00702]
    quaternion_OG_wxyz: [0.528068, 0.000000, 0.000000, 0.849202]
    opening_m: 0.0900
  - name: g05
    position_OG_m: [-0.03460, 0.01782, 0.05812]
    quaternion_OG_wxyz: [0.600477, -0.373400, 0.600477, 0.373400]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.01094, -0.00072, 0.08249]
    quaternion_OG_wxyz: [0.032719, 0.000000, 0.000000, 0.999465]
    opening_m: 0.0900
  - name: g07
    position_OG_m: [-0.00651, 0.00974, 0.06046]
    quaternion_OG_wxyz: [0.881921, 0.000000, 0.000000, -0.471397]
    opening_m: 0.0900
  - name: g08
    position_OG_m: [0.00155, -0.00031, 0.03787]
    quaternion_OG_wxyz: [0.069309, 0.703702, -0.069309, 0.703702]
    opening_m: 0.0900
  - name: g09
    position_OG_m: [-0.02993, -0.02232, 0.10072]
    quaternion_OG_wxyz: [0.258656, 0.441383, 0.804199, -0.302559]
    opening_m: 0.0241
  - name: g10
    position_OG_m: [0.00184, 0.03930, 0.09750]
    quaternion_OG_wxyz: [0.037510, -0.919431, 0.090556, 0.380841]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.04160, -0.00605, 0.10074]
    quaternion_OG_wxyz: [0.194660, 0.589793, 0.702637, -0.347206]
    opening_m: 0.0241
  - name: g12
    position_OG_m: [-0.03452, -0.01966, 0.10018]
    quaternion_OG_wxyz: [0.157936, -0.841528, 0.381292, 0.348572]
    opening_m: 0.0240
  - name: g13
    position_OG_m: [0.01591, -0.03554, 0.08951]
    quaternion_OG_wxyz: [0.160567, 0.688635, 0.160567, -0.688635]
    opening_m: 0.0240
  - name: g14
    position_OG_m: [-0.00247, 0.00016, 0.00251]
    quaternion_OG_wxyz: [0.382479, -0.030228, -0.923385, -0.012521]
    opening_m: 0.0900
  - name: g15
    position_OG_m: [0.00267, 0.01340, 0.09137]
    quaternion_OG_wxyz: [0.634393, 0.000000, 0.000000, -0.773010]
    opening_m: 0.0900
  - name: g16
    position_OG_m: [0.00041, -0.00062, 0.00081]
    quaternion_OG_wxyz: [0.814789, -0.180396, -0.337497, -0.435514]
    opening_m: 0.0900
  - name: g17
    position_OG_m: [-0.00680, -0.00776, 0.00855]
    quaternion_OG_wxyz: [0.841528, 0.157936, -0.348572, 0.381292]
    opening_m: 0.0900
  - name: g18
    position_OG_m: [-0.00920, 0.00183, 0.08901]
    quaternion_OG_wxyz: [0.000000, -0.995185, 0.098017, 0.000000]
    opening_m: 0.0900
  - name: g19
    position_OG_m: [0.00088, -0.01346, 0.05412]
    quaternion_OG_wxyz: [0.683592, 0.000000, 0.000000, 0.729864]
    opening_m: 0.0900
  - name: g20
    position_OG_m: [-0.01257, -0.00427, 0.04866]
    quaternion_OG_wxyz: [0.000000, 0.986643, 0.162895, 0.000000]
    opening_m: 0.0900
  - name: g21
    position_OG_m: [0.02729, 0.02783, 0.07902]
    quaternion_OG_wxyz: [0.249078, -0.661785, 0.249078, 0.661785]
    opening_m: 0.0240
  - name: g22
    position_OG_m: [0.00526, 0.00787, 0.07190]
    quaternion_OG_wxyz: [0.435514, 0.337497, 0.180396, -0.814789]
    opening_m: 0.0900
  - name: g23
    position_OG_m: [0.01387, -0.00276, 0.01393]
    quaternion_OG_wxyz: [0.000000, 0.098017, 0.995185, 0.000000]
    opening_m: 0.0900
