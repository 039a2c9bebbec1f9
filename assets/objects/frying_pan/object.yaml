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
    probability: 1.0000
grasps:
  - name: g00
    position_OG_m: [0.25531, 0.01110, 0.06413]
    quaternion_OG_wxyz: [0.687473, -0.518300, 0.306221, -0.406171]
    opening_m: 0.0319
  - name: g01
    position_OG_m: [-0.11905, -0.01309, 0.04834]
    quaternion_OG_wxyz: [0.371700, 0.666562, 0.626930, -0.156500]
    opening_m: 0.0240
  - name: g02
    position_OG_m: [0.08246, -0.08561, 0.04406]
    quaternion_OG_wxyz: [0.254327, 0.292486, 0.290900, -0.874727]
    opening_m: 0.0240
  - name: g03
    position_OG_m: [0.05021, 0.10818, 0.05078]
    quaternion_OG_wxyz: [0.001570, -0.887523, 0.244038, 0.390827]
    opening_m: 0.0239
  - name: g04
    position_OG_m: [0.19349, -0.00165, 0.04503]
    quaternion_OG_wxyz: [0.314427, -0.434566, -0.683761, 0.494731]
    opening_m: 0.0317
  - name: g05
    position_OG_m: [-0.01909, -0.11847, 0.04773]
    quaternion_OG_wxyz: [0.914637, 0.152170, 0.373494, 0.028024]
    opening_m: 0.0240
  - name: g06
    position_OG_m: [-0.07757, 0.09029, 0.04981]
    quaternion_OG_wxyz: [0.357795, 0.387279, 0.052569, -0.848077]
    opening_m: 0.0240
  - name: g07
    position_OG_m: [0.13669, -0.00051, 0.03129]
    quaternion_OG_wxyz: [0.420877, 0.404081, -0.623775, -0.520082]
    opening_m: 0.0319
  - name: g08
    position_OG_m: [0.30128, -0.00230, 0.07313]
    quaternion_OG_wxyz: [0.155076, 0.011891, 0.639971, 0.752494]
    opening_m: 0.0319
  - name: g09
    position_OG_m: [0.10850, 0.04613, 0.04278]
    quaternion_OG_wxyz: [0.455013, -0.277467, 0.275247, 0.800134]
    opening_m: 0.0239
  - name: g10
    position_OG_m: [0.26926, -0.00210, 0.06620]
    quaternion_OG_wxyz: [0.687473, 0.518299, 0.306221, 0.406172]
    opening_m: 0.0315
  - name: g11
    position_OG_m: [-0.09724, -0.07024, 0.05019]
    quaternion_OG_wxyz: [0.251432, -0.853941, 0.339739, 0.303553]
    opening_m: 0.0239
  - name: g12
    position_OG_m: [-0.04083, 0.11291, 0.05157]
    quaternion_OG_wxyz: [0.911893, -0.180544, 0.354751, 0.100031]
    opening_m: 0.0239
  - name: g13
    position_OG_m: [0.11058, -0.04056, 0.04293]
    quaternion_OG_wxyz: [0.123183, 0.715538, 0.574073, -0.378511]
    opening_m: 0.0239
  - name: g14
    position_OG_m: [-0.07521, -0.08997, 0.04060]
    quaternion_OG_wxyz: [0.403296, 0.375907, 0.834290, -0.002343]
    opening_m: 0.0240
  - name: g15
    position_OG_m: [-0.11907, 0.01252, 0.04825]
    quaternion_OG_wxyz: [0.666562, 0.371700, 0.156500, -0.626930]
    opening_m: 0.0240
  - name: g16
    position_OG_m: [0.06026, -0.10399, 0.05111]
    quaternion_OG_wxyz: [0.005023, -0.862095, -0.313605, 0.398019]
    opening_m: 0.0239
  - name: g17
    position_OG_m: [-0.10077, 0.06273, 0.04280]
    quaternion_OG_wxyz: [0.344791, 0.834480, 0.356418, -0.240270]
    opening_m: 0.0240
  - name: g18
    position_OG_m: [0.03021, 0.11396, 0.04255]
    quaternion_OG_wxyz: [0.365800, 0.040176, 0.916483, -0.156956]
    opening_m: 0.0239
  - name: g19
    position_OG_m: [-0.00216, -0.11958, 0.04773]
    quaternion_OG_wxyz: [0.382646, 0.087784, 0.910846, 0.127416]
    opening_m: 0.0240
  - name: g20
    position_OG_m: [0.20913, 0.00106, 0.04991]
    quaternion_OG_wxyz: [0.296662, 0.512284, -0.587876, -0.551324]
    opening_m: 0.0318
  - name: g21
    position_OG_m: [0.11499, 0.03424, 0.05035]
    quaternion_OG_wxyz: [0.682391, 0.161043, 0.359761, -0.615613]
    opening_m: 0.0239
  - name: g22
    position_OG_m: [0.08707, 0.08396, 0.05440]
    quaternion_OG_wxyz: [0.600577, 0.205443, 0.676604, -0.373240]
    opening_m: 0.0239
  - name: g23
    position_OG_m: [0.11538, -0.03323, 0.05113]
    quaternion_OG_wxyz: [0.493035, 0.238314, 0.318828, -0.773610]
    opening_m: 0.0239
