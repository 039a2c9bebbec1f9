# The mission's case: a partially occluded target that can be grasped once recognised.
suite: occluded
version: 1
description: "target 20-70 % visible from the start view, graspable"
seeds: 0..199
objects: 4..10
visible: 0.2..0.7
graspable: true
policies: [greedy, bfs]
