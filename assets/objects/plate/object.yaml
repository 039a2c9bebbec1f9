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
  - quaternion_PO_wxyz: [0.000000, 1.000000, 0.000000, 0.000000]
    z_m: 0.02400
    probability: 0.4502
grasps:
  - name: g00
    position_OG_m: [0.07133, -0.08826, 0.01188]
    quaternion_OG_wxyz: [0.163031, -0.409814, -0.576240, 0.688056]
    opening_m: 0.0250
  - name: g01
    position_OG_m: [-0.09442, 0.09782, 0.02369]
    quaternion_OG_wxyz: [0.698377, -0.543754, 0.452031, -0.110771]
    opening_m: 0.0250
  - name: g02
    position_OG_m: [0.11349, 0.06009, 0.01870]
    quaternion_OG_wxyz: [0.555632, -0.247822, 0.535200, -0.586019]
    opening_m: 0.0250
  - name: g03
    position_OG_m: [-0.08006, -0.10866, 0.02392]
    quaternion_OG_wxyz: [0.834604, 0.508874, 0.199820, -0.067499]
    opening_m: 0.0250
  - name: g04
    position_OG_m: [-0.13551, 0.01409, 0.02562]
    quaternion_OG_wxyz: [0.520578, 0.750045, 0.407371, -0.021932]
    opening_m: 0.0250
  - name: g05
    position_OG_m: [-0.01096, 0.13521, 0.02487]
    quaternion_OG_wxyz: [0.242307, 0.383612, -0.352596, -0.818416]
    opening_m: 0.0250
  - name: g06
    position_OG_m: [0.12782, -0.04100, 0.02349]
    quaternion_OG_wxyz: [0.332023, 0.025444, 0.546278, -0.768566]
    opening_m: 0.0250
  - name: g07
    position_OG_m: [0.01620, -0.13395, 0.02371]
    quaternion_OG_wxyz: [0.393937, -0.796756, -0.257123, 0.379316]
    opening_m: 0.0250
  - name: g08
    position_OG_m: [0.13070, 0.02040, 0.02154]
    quaternion_OG_wxyz: [0.363201, 0.032642, 0.564117, 0.740805]
    opening_m: 0.0250
  - name: g09
    position_OG_m: [0.05871, 0.11998, 0.02306]
    quaternion_OG_wxyz: [0.340787, 0.756538, -0.358846, -0.427486]
    opening_m: 0.0250
  - name: g10
    position_OG_m: [-0.03975, -0.12216, 0.01952]
    quaternion_OG_wxyz: [0.404282, 0.308597, 0.778387, 0.368017]
    opening_m: 0.0250
  - name: g11
    position_OG_m: [-0.11854, -0.06736, 0.02600]
    quaternion_OG_wxyz: [0.500000, 0.579295, 0.626846, 0.146566]
    opening_m: 0.0250
  - name: g12
    position_OG_m: [-0.11932, -0.02564, 0.01568]
    quaternion_OG_wxyz: [0.733526, 0.586444, -0.062619, -0.337790]
    opening_m: 0.0250
  - name: g13
    position_OG_m: [0.09188, 0.09887, 0.02397]
    quaternion_OG_wxyz: [0.165965, 0.121790, 0.828311, -0.521079]
    opening_m: 0.0250
  - name: g14
    position_OG_m: [-0.02761, 0.13190, 0.02487]
    quaternion_OG_wxyz: [0.420660, 0.849962, -0.077986, -0.307453]
    opening_m: 0.0250
  - name: g15
    position_OG_m: [-0.10610, 0.04103, 0.01199]
    quaternion_OG_wxyz: [0.662671, 0.706806, 0.020612, -0.246714]
    opening_m: 0.0250
  - name: g16
    position_OG_m: [0.13235, -0.03485, 0.02744]
    quaternion_OG_wxyz: [0.048605, -0.567167, -0.654667, 0.497363]
    opening_m: 0.0248
  - name: g17
    position_OG_m: [-0.06655, 0.11718, 0.02362]
    quaternion_OG_wxyz: [0.448881, -0.407621, 0.731285, -0.312367]
    opening_m: 0.0250
  - name: g18
    position_OG_m: [0.02340, -0.13261, 0.02324]
    quaternion_OG_wxyz: [0.324718, 0.150812, 0.823635, 0.439817]
    opening_m: 0.0250
  - name: g19
    position_OG_m: [0.04539, 0.12713, 0.02402]
    quaternion_OG_wxyz: [0.042016, 0.264532, -0.478438, -0.836274]
    opening_m: 0.0250
  - name: g20
    position_OG_m: [0.06934, -0.11672, 0.02555]
    quaternion_OG_wxyz: [0.755419, 0.270982, 0.445029, 0.397316]
    opening_m: 0.0250
  - name: g21
    position_OG_m: [0.10161, -0.08461, 0.02155]
    quaternion_OG_wxyz: [0.114474, -0.159091, 0.809566, 0.553344]
    opening_m: 0.0250
  - name: g22
    position_OG_m: [-0.03415, -0.12544, 0.01972]
    quaternion_OG_wxyz: [0.507113, -0.806608, -0.119215, 0.279298]
    opening_m: 0.0250
  - name: g23
    position_OG_m: [-0.13146, 0.03838, 0.02725]
    quaternion_OG_wxyz: [0.497363, -0.654667, 0.567167, -0.048605]
    opening_m: 0.0248
