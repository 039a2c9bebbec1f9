vantage_test(common/atomic_file_test.cc vantage_common)
vantage_test(common/parallel_test.cc vantage_common)
vantage_test(common/point_grid_test.cc vantage_common)
