vantage_test(sim/core/convert_test.cc vantage_sim)
vantage_test(sim/render/gl_context_test.cc vantage_sim)
