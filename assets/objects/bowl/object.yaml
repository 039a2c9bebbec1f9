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
name: bowl
description: "serving bowl, 24 cm, stoneware; a bowl of revolution with a flat foot"
source: "nominal 24 cm serving bowl (rim diameter as sold); 70 mm tall, 110 mm foot, 5 mm wall: typical proportions of such bowls; 0.75 kg typical for stoneware"
extent_m: [0.2400, 0.2400, 0.0700]
mass_kg: 0.750
com_O_m: [0.00000, 0.00000, 0.02949]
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
  - quaternion_PO_wxyz: [1.000000, 0.000000, 0.000000, 0.000000]
    z_m: 0.00000
    probability: 0.6560
    usable_grasps: [g00, g01, g02, g03, g04, g05, g06, g07, g08, g09, g10, g11, g12, g13, g14, g15, g16, g17, g18, g19, g20, g21, g22, g23]
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.07000
    probability: 0.3440
    usable_grasps: []
grasps:
  - name: g00
    position_OG_m: [-0.07224, -0.09158, 0.05894]
    quaternion_OG_wxyz: [0.321603, -0.685511, 0.173422, 0.629739]
    opening_m: 0.0250
  - name: g01
    position_OG_m: [0.07487, 0.09236, 0.06727]
    quaternion_OG_wxyz: [0.333878, 0.225504, 0.890976, -0.209368]
    opening_m: 0.0250
  - name: g02
    position_OG_m: [-0.09255, 0.07395, 0.07094]
    quaternion_OG_wxyz: [0.455490, 0.363702, 0.129826, -0.802119]
    opening_m: 0.0250
  - name: g03
    position_OG_m: [0.10266, -0.05728, 0.07207]
    quaternion_OG_wxyz: [0.188660, 0.780996, 0.493348, -0.333257]
    opening_m: 0.0250
  - name: g04
    position_OG_m: [-0.00423, 0.11855, 0.07080]
    quaternion_OG_wxyz: [0.044424, 0.920857, -0.053749, -0.383615]
    opening_m: 0.0250
  - name: g05
    position_OG_m: [0.04201, -0.10982, 0.07476]
    quaternion_OG_wxyz: [0.374922, -0.143964, 0.912479, 0.078042]
    opening_m: 0.0250
  - name: g06
    position_OG_m: [0.11736, 0.01144, 0.06952]
    quaternion_OG_wxyz: [0.656914, 0.219571, 0.317676, -0.647561]
    opening_m: 0.0250
  - name: g07
    position_OG_m: [-0.11783, 0.00987, 0.07467]
    quaternion_OG_wxyz: [0.718209, -0.254928, 0.285769, 0.580967]
    opening_m: 0.0250
  - name: g08
    position_OG_m: [-0.11321, -0.03282, 0.06868]
    quaternion_OG_wxyz: [0.763285, 0.268774, 0.277298, -0.517941]
    opening_m: 0.0250
  - name: g09
    position_OG_m: [0.00621, -0.11758, 0.06145]
    quaternion_OG_wxyz: [0.138926, -0.908857, -0.092481, 0.382263]
    opening_m: 0.0250
  - name: g10
    position_OG_m: [-0.07487, 0.09129, 0.07481]
    quaternion_OG_wxyz: [0.126312, 0.885881, 0.261835, -0.361528]
    opening_m: 0.0250
  - name: g11
    position_OG_m: [0.11270, 0.03338, 0.07349]
    quaternion_OG_wxyz: [0.301831, 0.532750, 0.754668, -0.235692]
    opening_m: 0.0250
  - name: g12
    position_OG_m: [-0.02324, 0.11678, 0.07107]
    quaternion_OG_wxyz: [0.173485, 0.386131, 0.006028, -0.905963]
    opening_m: 0.0250
  - name: g13
    position_OG_m: [0.06363, 0.09882, 0.06080]
    quaternion_OG_wxyz: [0.035229, 0.853960, -0.324551, -0.405188]
    opening_m: 0.0250
  - name: g14
    position_OG_m: [-0.02438, -0.11581, 0.07492]
    quaternion_OG_wxyz: [0.380110, 0.156982, 0.910329, -0.046614]
    opening_m: 0.0250
  - name: g15
    position_OG_m: [0.10041, -0.06179, 0.06473]
    quaternion_OG_wxyz: [0.286614, -0.394989, 0.829863, 0.270486]
    opening_m: 0.0250
  - name: g16
    position_OG_m: [-0.10237, -0.05791, 0.07270]
    quaternion_OG_wxyz: [0.493348, -0.333257, 0.188660, 0.780996]
    opening_m: 0.0250
  - name: g17
    position_OG_m: [-0.10730, 0.04264, 0.05436]
    quaternion_OG_wxyz: [0.634481, -0.500473, 0.499526, 0.312145]
    opening_m: 0.0250
  - name: g18
    position_OG_m: [0.03116, 0.11420, 0.07193]
    quaternion_OG_wxyz: [0.071959, -0.689235, 0.157972, 0.703436]
    opening_m: 0.0250
  - name: g19
    position_OG_m: [0.07600, -0.09047, 0.07165]
    quaternion_OG_wxyz: [0.645173, -0.207809, 0.675881, 0.289400]
    opening_m: 0.0250
  - name: g20
    position_OG_m: [0.11525, -0.02587, 0.07137]
    quaternion_OG_wxyz: [0.517909, -0.414036, 0.573214, 0.481425]
    opening_m: 0.0250
  - name: g21
    position_OG_m: [0.10406, 0.04363, 0.04782]
    quaternion_OG_wxyz: [0.235885, -0.506390, 0.493528, 0.666602]
    opening_m: 0.0250
  - name: g22
    position_OG_m: [-0.04045, -0.11036, 0.07492]
    quaternion_OG_wxyz: [0.912479, 0.078042, 0.374922, -0.143964]
    opening_m: 0.0250
  - name: g23
    position_OG_m: [-0.05356, 0.10611, 0.06928]
    quaternion_OG_wxyz: [0.236657, 0.702283, 0.082458, -0.666328]
    opening_m: 0.0250
