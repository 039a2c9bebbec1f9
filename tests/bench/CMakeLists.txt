vantage_bench(bench/pose_bench.cc vantage_sim)
