# Paper scene 3 (draft): where the torso matters. A mug whose handle faces the robot stands
# right behind a cup of the same height; from the low torso the cup hides the mug's lower
# body and handle, raising the torso (Action(i, j) with j > 0) looks over it.
format_version: 1
seed: 3
table: {shape: round, radius_m: 0.5, height_m: 0.75, thickness_m: 0.04}
robot:
  start_view: {base_angle_rad: 0.0, torso_m: 0.0}
objects:
  - name: target_mug
    class: mug
    pose: {position: [-0.06, 0.0, 0.75], quaternion_wxyz: [0.9659258, 0.0, 0.0, 0.2588190]}
  - name: cup_0
    class: cup
    pose: {position: [0.06, 0.0, 0.75], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
target: target_mug
