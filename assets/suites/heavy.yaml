# Heavily occluded targets, graspable or not: reported, with no target rate.
suite: heavy
version: 1
description: "target 5-30 % visible from the start view"
seeds: 0..199
objects: 4..10
visible: 0.05..0.3
policies: [greedy, bfs]
