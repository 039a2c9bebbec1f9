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
name: mug
description: "11 oz mug, ceramic, one loop handle"
source: "standard 11 oz (325 ml) mug, 82 mm x 95 mm (the common sublimation-blank size); loop handle 56 mm tall standing out 32 mm: typical; 0.34 kg typical ceramic"
extent_m: [0.1165, 0.0820, 0.0950]
mass_kg: 0.340
com_O_m: [0.00350, 0.00000, 0.03720]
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
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
  - label: 1
    type: none
stable_poses:
  - quaternion_PO_wxyz: [0.707107, -0.613098, 0.352294, 0.000000]
    z_m: 0.04100
    probability: 0.3415
    usable_grasps: [g10, g11, g12, g14, g19, g21]
  - quaternion_PO_wxyz: [0.707107, 0.613098, 0.352294, 0.000000]
    z_m: 0.04100
    probability: 0.3413
    usable_grasps: [g04, g06, g07, g10, g15, g18]
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.1705
    usable_grasps: [g00, g03, g04, g06, g07, g08, g09, g10, g11, g12, g14, g15, g16, g17, g18, g19, g20]
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.09500
    probability: 0.0903
    usable_grasps: [g01, g02, g05, g06, g12, g13, g17, g21, g22, g23]
  - quaternion_PO_wxyz: [0.707107, 0.046247, -0.705593, 0.000000]
    z_m: 0.04091
    probability: 0.0423
    usable_grasps: [g00, g02, g08, g09, g13, g15, g16]
  - quaternion_PO_wxyz: [0.707107, -0.137950, -0.693520, 0.000000]
    z_m: 0.04091
    probability: 0.0141
    usable_grasps: [g00, g02, g08, g09, g15]
grasps:
  - name: g00
    position_OG_m: [0.00890, -0.00439, 0.07372]
    quaternion_OG_wxyz: [0.209791, -0.372687, 0.086898, 0.899745]
    opening_m: 0.0900
  - name: g01
    position_OG_m: [0.00145, -0.00071, 0.00584]
    quaternion_OG_wxyz: [0.086898, 0.899745, -0.209791, 0.372687]
    opening_m: 0.0900
  - name: g02
    position_OG_m: [0.06828, -0.00011, 0.03550]
    quaternion_OG_wxyz: [0.170873, 0.387607, 0.008229, 0.905812]
    opening_m: 0.0313
  - name: g03
    position_OG_m: [-0.01383, -0.00469, 0.09193]
    quaternion_OG_wxyz: [0.000000, 0.986643, 0.162895, 0.000000]
    opening_m: 0.0900
  - name: g04
    position_OG_m: [-0.03688, 0.01943, 0.10114]
    quaternion_OG_wxyz: [0.378511, -0.574073, 0.715538, 0.123183]
    opening_m: 0.0240
  - name: g05
    position_OG_m: [0.00585, -0.01187, 0.00010]
    quaternion_OG_wxyz: [0.528068, 0.000000, 0.000000, 0.849202]
    opening_m: 0.0900
  - name: g06
    position_OG_m: [-0.00084, 0.01281, 0.04716]
    quaternion_OG_wxyz: [0.729864, 0.000000, 0.000000, -0.683592]
    opening_m: 0.0900
  - name: g07
    position_OG_m: [0.01449, 0.03433, 0.10166]
    quaternion_OG_wxyz: [0.225304, -0.891035, 0.218201, 0.328151]
    opening_m: 0.0239
  - name: g08
    position_OG_m: [0.07079, 0.00010, 0.04304]
    quaternion_OG_wxyz: [0.372057, -0.143218, 0.912313, 0.093522]
    opening_m: 0.0313
  - name: g09
    position_OG_m: [0.03891, -0.00644, 0.10107]
    quaternion_OG_wxyz: [0.538139, 0.311063, 0.222905, -0.750972]
    opening_m: 0.0240
  - name: g10
    position_OG_m: [-0.03776, -0.00963, 0.05830]
    quaternion_OG_wxyz: [0.448584, -0.546601, 0.448584, 0.546601]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.02552, -0.02773, 0.10142]
    quaternion_OG_wxyz: [0.831345, -0.284994, 0.277891, 0.387841]
    opening_m: 0.0239
  - name: g12
    position_OG_m: [-0.00557, -0.01129, 0.04510]
    quaternion_OG_wxyz: [0.849202, 0.000000, 0.000000, 0.528068]
    opening_m: 0.0900
  - name: g13
    position_OG_m: [0.00859, 0.00423, 0.02080]
    quaternion_OG_wxyz: [0.372687, 0.209791, -0.899745, 0.086898]
    opening_m: 0.0900
  - name: g14
    position_OG_m: [-0.01286, -0.03482, 0.10101]
    quaternion_OG_wxyz: [0.906711, -0.082576, 0.389392, -0.139393]
    opening_m: 0.0241
  - name: g15
    position_OG_m: [0.03330, 0.02021, 0.05748]
    quaternion_OG_wxyz: [0.623613, 0.333328, 0.623613, -0.333328]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [-0.00693, 0.03873, 0.10041]
    quaternion_OG_wxyz: [0.150496, 0.377572, 0.062337, -0.911540]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [-0.01390, 0.00277, 0.04253]
    quaternion_OG_wxyz: [0.000000, -0.995185, 0.098017, 0.000000]
    opening_m: 0.0900
  - name: g18
    position_OG_m: [-0.00770, 0.01152, 0.09270]
    quaternion_OG_wxyz: [0.000000, -0.881921, 0.471397, 0.000000]
    opening_m: 0.0900
  - name: g19
    position_OG_m: [-0.02771, -0.02857, 0.10141]
    quaternion_OG_wxyz: [0.435514, -0.337497, 0.180396, 0.814789]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.00564, -0.00844, 0.09270]
    quaternion_OG_wxyz: [0.471397, 0.000000, 0.000000, 0.881921]
    opening_m: 0.0900
  - name: g21
    position_OG_m: [-0.00547, -0.00819, 0.01908]
    quaternion_OG_wxyz: [0.180396, -0.814789, -0.435514, -0.337497]
    opening_m: 0.0900
  - name: g22
    position_OG_m: [-0.01362, -0.00462, 0.00477]
    quaternion_OG_wxyz: [0.986643, 0.000000, 0.000000, 0.162895]
    opening_m: 0.0900
  - name: g23
    position_OG_m: [0.00546, 0.00818, 0.00475]
    quaternion_OG_wxyz: [0.000000, -0.471397, 0.881921, 0.000000]
    opening_m: 0.0900
