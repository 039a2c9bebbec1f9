# The four hand-made scenes of assets/scenes (the paper's setting); a campaign numbers them
# 0..3 in this order.
suite: paper
version: 1
description: "the four paper scenes of assets/scenes"
scenes:
  - ../scenes/paper_scene_1.yaml
  - ../scenes/paper_scene_2.yaml
  - ../scenes/paper_scene_3.yaml
  - ../scenes/paper_scene_4.yaml
policies: [greedy, bfs]
