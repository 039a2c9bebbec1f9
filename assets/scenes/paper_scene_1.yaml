# Paper scene 1 (draft): a mug whose handle is hidden behind its body from the start view.
format_version: 1
seed: 1
table: {shape: round, radius_m: 0.5, height_m: 0.75, thickness_m: 0.04}
robot:
  start_view: {base_angle_rad: 0.0, torso_m: 0.1}
objects:
  - name: target_mug
    class: mug
    pose: {position: [0.0, 0.0, 0.75], quaternion_wxyz: [0.0, 0.0, 0.0, 1.0]}
  - name: pitcher_0
    class: pitcher
    pose: {position: [0.16, -0.10, 0.75], quaternion_wxyz: [0.7071068, 0.0, 0.0, 0.7071068]}
target: target_mug
