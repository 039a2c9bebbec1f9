vantage_bench(bench/pose_bench.cc vantage_sim)
vantage_bench(bench/laser_bench.cc vantage_sim)
# Embree 3 (Debian's libembree-dev) is optional and for this benchmark only: when found, it
# also measures Embree's single-ray rtcIntersect1 on the same triangles and prints the ratio.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  target_link_libraries(bench_laser_bench PRIVATE embree)
  target_compile_definitions(bench_laser_bench PRIVATE VANTAGE_HAVE_EMBREE=1)
endif()
vantage_bench(bench/decision_bench.cc vantage_planner)
vantage_bench(bench/object_database_bench.cc vantage_planner)
vantage_bench(bench/settle_bench.cc vantage_sim)
vantage_bench(bench/render_bench.cc vantage_sim)
vantage_bench(bench/perception_bench.cc vantage_planner)
