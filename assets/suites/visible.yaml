# Mostly unoccluded targets that an oracle knowing the pose could grasp: what every policy
# should win. Dev seeds 0..199; pass other seeds with `vantage campaign --suite visible --seeds`.
suite: visible
version: 1
description: "target at least 90 % visible from the start view, graspable"
seeds: 0..199
objects: 4..10
visible: 0.9..1.0
graspable: true
policies: [greedy, bfs]
