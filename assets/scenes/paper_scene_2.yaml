# Paper scene 2 (draft): the same kind as scene 1 with base actions. A mug whose handle points
# sideways (+y) is hidden behind a cooking pot from the start view; small base rotations keep
# it hidden (the pot on one side, the mug's own body on the other), so the robot must travel
# farther around the table (θ ≈ +1.2 rad) to see it. Cup and mug agree until then.
format_version: 1
seed: 2
table: {shape: round, radius_m: 0.5, height_m: 0.75, thickness_m: 0.04}
robot:
  start_view: {base_angle_rad: 0.0, torso_m: 0.1}
objects:
  - name: target_mug
    class: mug
    pose: {position: [0.0, 0.05, 0.75], quaternion_wxyz: [0.7071068, 0.0, 0.0, 0.7071068]}
  - name: pot_0
    class: cooking_pot
    pose: {position: [0.17, 0.16, 0.75], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
target: target_mug
