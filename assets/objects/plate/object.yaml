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
name: plate
description: "dinner plate, 26.7 cm (10.5 in), ceramic"
source: "standard 10.5 in (267 mm) dinner plate; 170 mm flat well, 24 mm tall, 5 mm thick: typical; 0.6 kg typical ceramic"
extent_m: [0.2670, 0.2670, 0.0240]
mass_kg: 0.600
com_O_m: [0.00000, 0.00000, 0.00815]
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
template_cloud: template.pcd
symmetry:
  - label: 0
    type: revolution
    axis_O: [0.000000, 0.000000, 1.000000]
    point_O: [0.00000, 0.00000, 0.00000]
stable_poses:
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.5498
    usable_grasps: []
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.02400
    probability: 0.4502
    usable_grasps: []
grasps:
  - name: g00
    position_OG_m: [0.07866, -0.09662, 0.01639]
    quaternion_OG_wxyz: [0.163031, -0.409814, -0.576240, 0.688056]
    opening_m: 0.0250
  - name: g01
    position_OG_m: [-0.06586, 0.10711, 0.01686]
    quaternion_OG_wxyz: [0.675920, -0.548203, 0.446625, -0.207683]
    opening_m: 0.0250
  - name: g02
    position_OG_m: [-0.12414, -0.04413, 0.02129]
    quaternion_OG_wxyz: [0.536447, 0.621559, 0.542560, 0.177534]
    opening_m: 0.0250
  - name: g03
    position_OG_m: [0.12045, 0.05208, 0.02030]
    quaternion_OG_wxyz: [0.527837, -0.197113, 0.544350, -0.621464]
    opening_m: 0.0250
  - name: g04
    position_OG_m: [-0.00924, -0.13565, 0.02586]
    quaternion_OG_wxyz: [0.400629, -0.842599, -0.133832, 0.334086]
    opening_m: 0.0250
  - name: g05
    position_OG_m: [0.02189, 0.12802, 0.02071]
    quaternion_OG_wxyz: [0.077986, 0.307453, -0.420660, -0.849962]
    opening_m: 0.0250
  - name: g06
    position_OG_m: [-0.13169, 0.02984, 0.02251]
    quaternion_OG_wxyz: [0.666457, 0.699750, 0.101736, -0.236295]
    opening_m: 0.0250
  - name: g07
    position_OG_m: [0.13634, -0.02092, 0.02597]
    quaternion_OG_wxyz: [0.275835, -0.143514, 0.692390, 0.651088]
    opening_m: 0.0250
  - name: g08
    position_OG_m: [-0.06580, -0.10979, 0.01845]
    quaternion_OG_wxyz: [0.452821, 0.422239, 0.688387, 0.377876]
    opening_m: 0.0250
  - name: g09
    position_OG_m: [-0.08921, -0.09499, 0.02000]
    quaternion_OG_wxyz: [0.562121, -0.809979, 0.093613, 0.138531]
    opening_m: 0.0250
  - name: g10
    position_OG_m: [0.06782, 0.11020, 0.01915]
    quaternion_OG_wxyz: [0.688372, -0.377897, 0.452822, -0.422243]
    opening_m: 0.0250
  - name: g11
    position_OG_m: [0.09070, 0.09192, 0.01991]
    quaternion_OG_wxyz: [0.187578, 0.144115, 0.840901, -0.486756]
    opening_m: 0.0250
  - name: g12
    position_OG_m: [-0.00035, -0.12973, 0.02039]
    quaternion_OG_wxyz: [0.188654, -0.359573, -0.377921, 0.832042]
    opening_m: 0.0250
  - name: g13
    position_OG_m: [0.00806, 0.13213, 0.02166]
    quaternion_OG_wxyz: [0.796386, -0.445744, 0.347387, -0.215415]
    opening_m: 0.0250
  - name: g14
    position_OG_m: [0.04680, -0.11278, 0.01559]
    quaternion_OG_wxyz: [0.714529, 0.406683, 0.427137, 0.376312]
    opening_m: 0.0250
  - name: g15
    position_OG_m: [-0.03621, 0.12320, 0.01867]
    quaternion_OG_wxyz: [0.399623, -0.328780, 0.737597, -0.433770]
    opening_m: 0.0250
  - name: g16
    position_OG_m: [-0.12407, -0.04007, 0.02007]
    quaternion_OG_wxyz: [0.758161, 0.578794, -0.011644, -0.300090]
    opening_m: 0.0250
  - name: g17
    position_OG_m: [-0.11480, 0.06436, 0.02063]
    quaternion_OG_wxyz: [0.530293, -0.585611, 0.567352, -0.232293]
    opening_m: 0.0250
  - name: g18
    position_OG_m: [0.12956, 0.04041, 0.02563]
    quaternion_OG_wxyz: [0.357443, -0.055932, 0.518029, 0.775082]
    opening_m: 0.0250
  - name: g19
    position_OG_m: [-0.09567, 0.09578, 0.02410]
    quaternion_OG_wxyz: [0.520853, 0.828402, 0.121941, -0.166111]
    opening_m: 0.0250
  - name: g20
    position_OG_m: [0.12028, -0.04857, 0.01924]
    quaternion_OG_wxyz: [0.212287, -0.516115, -0.621105, 0.550262]
    opening_m: 0.0250
  - name: g21
    position_OG_m: [0.10350, -0.07893, 0.01980]
    quaternion_OG_wxyz: [0.146388, 0.101470, 0.569978, -0.802122]
    opening_m: 0.0250
  - name: g22
    position_OG_m: [0.12172, -0.00125, 0.01545]
    quaternion_OG_wxyz: [0.100840, 0.385042, -0.709863, -0.581093]
    opening_m: 0.0250
  - name: g23
    position_OG_m: [-0.12885, 0.00370, 0.01891]
    quaternion_OG_wxyz: [0.709859, -0.581104, -0.100858, 0.385027]
    opening_m: 0.0250
