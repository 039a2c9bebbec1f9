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
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.07000
    probability: 0.3440
grasps:
  - name: g00
    position_OG_m: [-0.07224, -0.09158, 0.05894]
    quaternion_OG_wxyz: [0.321603, -0.685511, 0.173422, 0.629739]
    opening_m: 0.0250
  - name: g01
    position_OG_m: [0.04432, 0.11117, 0.07572]
    quaternion_OG_wxyz: [0.354751, 0.100031, 0.911893, -0.180544]
    opening_m: 0.0250
  - name: g02
    position_OG_m: [0.11011, -0.04214, 0.06917]
    quaternion_OG_wxyz: [0.176227, 0.735817, 0.556277, -0.343618]
    opening_m: 0.0250
  - name: g03
    position_OG_m: [-0.07487, 0.09129, 0.07481]
    quaternion_OG_wxyz: [0.126312, 0.885881, 0.261835, -0.361528]
    opening_m: 0.0250
  - name: g04
    position_OG_m: [0.04201, -0.10982, 0.07476]
    quaternion_OG_wxyz: [0.374922, -0.143964, 0.912479, 0.078042]
    opening_m: 0.0250
  - name: g05
    position_OG_m: [0.10990, 0.04165, 0.07361]
    quaternion_OG_wxyz: [0.747058, 0.210052, 0.320205, -0.543371]
    opening_m: 0.0250
  - name: g06
    position_OG_m: [-0.11452, 0.02652, 0.07467]
    quaternion_OG_wxyz: [0.305781, -0.591068, 0.709920, 0.230544]
    opening_m: 0.0250
  - name: g07
    position_OG_m: [-0.11734, -0.00988, 0.06853]
    quaternion_OG_wxyz: [0.647561, -0.317676, 0.219571, 0.656914]
    opening_m: 0.0250
  - name: g08
    position_OG_m: [0.00516, 0.11826, 0.06707]
    quaternion_OG_wxyz: [0.916178, -0.090935, 0.383458, -0.072859]
    opening_m: 0.0250
  - name: g09
    position_OG_m: [0.00907, -0.11794, 0.07304]
    quaternion_OG_wxyz: [0.918648, -0.021654, 0.382345, 0.097108]
    opening_m: 0.0250
  - name: g10
    position_OG_m: [-0.04851, 0.10705, 0.07402]
    quaternion_OG_wxyz: [0.376214, -0.216123, 0.898130, 0.071526]
    opening_m: 0.0250
  - name: g11
    position_OG_m: [-0.10603, -0.05049, 0.07269]
    quaternion_OG_wxyz: [0.215447, -0.787896, 0.482252, 0.316600]
    opening_m: 0.0250
  - name: g12
    position_OG_m: [0.11415, -0.02932, 0.07531]
    quaternion_OG_wxyz: [0.301740, -0.532697, 0.754703, 0.235817]
    opening_m: 0.0250
  - name: g13
    position_OG_m: [0.10373, 0.05630, 0.07541]
    quaternion_OG_wxyz: [0.429631, -0.329939, 0.194415, 0.817778]
    opening_m: 0.0250
  - name: g14
    position_OG_m: [-0.02438, -0.11581, 0.07492]
    quaternion_OG_wxyz: [0.380110, 0.156982, 0.910329, -0.046614]
    opening_m: 0.0250
  - name: g15
    position_OG_m: [0.06973, 0.09510, 0.07398]
    quaternion_OG_wxyz: [0.119874, -0.862212, 0.331562, 0.363713]
    opening_m: 0.0250
  - name: g16
    position_OG_m: [0.08731, -0.07964, 0.07189]
    quaternion_OG_wxyz: [0.624864, -0.251569, 0.660843, 0.330977]
    opening_m: 0.0250
  - name: g17
    position_OG_m: [-0.10600, 0.05052, 0.07233]
    quaternion_OG_wxyz: [0.787896, -0.215447, 0.316600, 0.482252]
    opening_m: 0.0250
  - name: g18
    position_OG_m: [0.11835, 0.00300, 0.07300]
    quaternion_OG_wxyz: [0.485340, 0.450668, 0.544884, -0.514242]
    opening_m: 0.0250
  - name: g19
    position_OG_m: [-0.04045, -0.11036, 0.07492]
    quaternion_OG_wxyz: [0.912479, 0.078042, 0.374922, -0.143964]
    opening_m: 0.0250
  - name: g20
    position_OG_m: [-0.02031, 0.11588, 0.07815]
    quaternion_OG_wxyz: [0.704783, -0.081312, 0.702416, 0.057285]
    opening_m: 0.0250
  - name: g21
    position_OG_m: [-0.10237, -0.05791, 0.07270]
    quaternion_OG_wxyz: [0.493348, -0.333257, 0.188660, 0.780996]
    opening_m: 0.0250
  - name: g22
    position_OG_m: [-0.09307, 0.07337, 0.07349]
    quaternion_OG_wxyz: [0.660830, -0.330944, 0.624881, 0.251603]
    opening_m: 0.0250
  - name: g23
    position_OG_m: [0.09193, 0.07444, 0.07222]
    quaternion_OG_wxyz: [0.624881, 0.251603, 0.660830, -0.330944]
    opening_m: 0.0250
