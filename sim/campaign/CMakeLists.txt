# vantage_campaign: campaigns of episodes run as worker processes (planning, results, summaries,
# failures, Slurm). It includes no other sim module: it runs `vantage episode` and reads what
# that writes, so it builds on common/ alone.
file(GLOB campaign_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB campaign_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")

add_library(vantage_campaign ${campaign_sources} ${campaign_headers})
target_include_directories(vantage_campaign PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_campaign PUBLIC vantage_common nlohmann_json::nlohmann_json)
vantage_strict(vantage_campaign)
