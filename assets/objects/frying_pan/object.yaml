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
name: frying_pan
description: "frying pan, 24 cm, aluminium, one long handle"
source: "nominal 24 cm frying pan (rim diameter as sold); 190 mm base, 45 mm deep, 190 mm handle rising 12 degrees: typical of such pans; 0.9 kg typical for aluminium"
extent_m: [0.4220, 0.2400, 0.0792]
mass_kg: 0.900
com_O_m: [0.02751, 0.00000, 0.01756]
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
    probability: 0.6078
    usable_grasps: [g00, g01, g02, g04, g05, g06, g07, g08, g09, g10, g11, g12, g14, g16, g17, g18, g19, g20, g22, g23]
  - quaternion_PO_wxyz: [0.040872, 0.065348, -0.997025, 0.000000]
    z_m: 0.05452
    probability: 0.3922
    usable_grasps: []
grasps:
  - name: g00
    position_OG_m: [0.26110, 0.00059, 0.06413]
    quaternion_OG_wxyz: [0.687473, -0.518300, 0.306221, -0.406171]
    opening_m: 0.0319
  - name: g01
    position_OG_m: [-0.10631, -0.05458, 0.04601]
    quaternion_OG_wxyz: [0.539143, -0.408841, 0.054956, 0.734271]
    opening_m: 0.0240
  - name: g02
    position_OG_m: [0.03679, 0.11382, 0.04816]
    quaternion_OG_wxyz: [0.076381, 0.891596, -0.205922, -0.396004]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [0.14200, -0.01112, 0.03307]
    quaternion_OG_wxyz: [0.415230, 0.325858, 0.627548, 0.572350]
    opening_m: 0.0319
  - name: g04
    position_OG_m: [0.04153, -0.11158, 0.04478]
    quaternion_OG_wxyz: [0.343630, -0.078812, 0.907542, 0.228200]
    opening_m: 0.0240
  - name: g05
    position_OG_m: [-0.10691, 0.05396, 0.04864]
    quaternion_OG_wxyz: [0.531446, 0.395090, 0.080978, -0.744924]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [0.29932, -0.00438, 0.07310]
    quaternion_OG_wxyz: [0.523686, 0.342872, 0.540502, 0.562183]
    opening_m: 0.0309
  - name: g07
    position_OG_m: [0.11499, 0.03424, 0.05035]
    quaternion_OG_wxyz: [0.682391, 0.161043, 0.359761, -0.615613]
    opening_m: 0.0239
  - name: g08
    position_OG_m: [-0.04152, -0.11175, 0.04679]
    quaternion_OG_wxyz: [0.910470, 0.199619, 0.350436, -0.091600]
    opening_m: 0.0240
  - name: g09
    position_OG_m: [-0.06767, 0.09916, 0.05159]
    quaternion_OG_wxyz: [0.891035, -0.225304, 0.328151, 0.218201]
    opening_m: 0.0239
  - name: g10
    position_OG_m: [-0.02216, 0.11478, 0.03955]
    quaternion_OG_wxyz: [0.390167, -0.147240, 0.903120, -0.102297]
    opening_m: 0.0240
  - name: g11
    position_OG_m: [0.08474, 0.08440, 0.04730]
    quaternion_OG_wxyz: [0.267464, -0.304759, 0.264150, 0.875106]
    opening_m: 0.0240
  - name: g12
    position_OG_m: [0.08626, -0.08283, 0.05040]
    quaternion_OG_wxyz: [0.062442, 0.818472, 0.418021, -0.389183]
    opening_m: 0.0239
  - name: g13
    position_OG_m: [0.21503, -0.00333, 0.05140]
    quaternion_OG_wxyz: [0.551323, -0.587875, -0.512285, 0.296664]
    opening_m: 0.0312
  - name: g14
    position_OG_m: [0.10461, -0.05092, 0.03788]
    quaternion_OG_wxyz: [0.230144, -0.420114, 0.808299, 0.342331]
    opening_m: 0.0240
  - name: g15
    position_OG_m: [0.19654, -0.00442, 0.04615]
    quaternion_OG_wxyz: [0.314428, 0.434567, -0.683761, -0.494730]
    opening_m: 0.0309
  - name: g16
    position_OG_m: [-0.11523, -0.03072, 0.04474]
    quaternion_OG_wxyz: [0.356689, -0.779096, 0.472057, 0.207229]
    opening_m: 0.0240
  - name: g17
    position_OG_m: [-0.11589, 0.03000, 0.05002]
    quaternion_OG_wxyz: [0.771253, -0.305821, 0.248668, 0.499807]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [0.28986, 0.00068, 0.07096]
    quaternion_OG_wxyz: [0.101635, 0.276981, -0.650601, -0.699765]
    opening_m: 0.0319
  - name: g19
    position_OG_m: [-0.02545, -0.11721, 0.04679]
    quaternion_OG_wxyz: [0.396004, 0.205922, 0.891596, 0.076381]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.02019, -0.11409, 0.03656]
    quaternion_OG_wxyz: [0.897016, 0.131486, 0.390983, 0.158763]
    opening_m: 0.0240
  - name: g21
    position_OG_m: [0.14138, -0.00128, 0.03160]
    quaternion_OG_wxyz: [0.542117, -0.388978, 0.521952, -0.531386]
    opening_m: 0.0317
  - name: g22
    position_OG_m: [0.08474, 0.08192, 0.04281]
    quaternion_OG_wxyz: [0.813786, 0.046972, 0.395270, -0.423448]
    opening_m: 0.0239
  - name: g23
    position_OG_m: [-0.07521, -0.08997, 0.04060]
    quaternion_OG_wxyz: [0.691866, 0.346396, 0.616449, -0.146019]
    opening_m: 0.0240
