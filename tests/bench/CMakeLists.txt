vantage_bench(bench/pose_bench.cc vantage_sim)
vantage_bench(bench/laser_bench.cc vantage_sim)
vantage_bench(bench/decision_bench.cc vantage_planner)
vantage_bench(bench/object_database_bench.cc vantage_planner)
