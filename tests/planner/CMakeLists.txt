vantage_test(planner/core/pose_test.cc vantage_planner)
