# Paper scene 4 (draft): the torso again, with a taller occluder. A mug whose handle points
# toward the robot but to one side stands behind a pitcher (taller than the mug); from the
# low torso the pitcher hides all but the mug's rim, raising the torso (Action(i, j), j > 0)
# looks over the pitcher onto the mug, and a small base move shows the handle past its side.
format_version: 1
seed: 4
table: {shape: round, radius_m: 0.5, height_m: 0.75, thickness_m: 0.04}
robot:
  start_view: {base_angle_rad: 0.0, torso_m: 0.0}
objects:
  - name: target_mug
    class: mug
    pose: {position: [-0.07, 0.02, 0.75], quaternion_wxyz: [0.8660254, 0.0, 0.0, 0.5]}
  - name: pitcher_0
    class: pitcher
    pose: {position: [0.09, -0.01, 0.75], quaternion_wxyz: [0.7071068, 0.0, 0.0, -0.7071068]}
target: target_mug
