{voxel_m: 1}: 2
