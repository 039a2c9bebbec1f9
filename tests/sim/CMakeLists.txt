vantage_test(sim/core/convert_test.cc vantage_sim)
vantage_test(sim/render/gl_context_test.cc vantage_sim)
vantage_test(sim/core/triangle_mesh_test.cc vantage_sim)
vantage_test(sim/core/mesh_io_test.cc vantage_sim)
