vantage_test(planner/core/pose_test.cc vantage_planner)
vantage_test(planner/core/atomic_file_test.cc vantage_planner)
