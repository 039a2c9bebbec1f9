#include "planner/perception/params.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vantage::planner {
namespace {

TEST(PerceptionParams, YamlRoundTripKeepsEveryField) {
  PerceptionParams p;
  p.fitness_threshold_m = 0.0123;
  p.symmetric_poses = 12;
  p.seed = 99;
  p.voxel_m = 0.0;
  const PerceptionParams q = PerceptionParamsFromYaml(ToYaml(p));
  EXPECT_EQ(ToYaml(q), ToYaml(p));
  EXPECT_DOUBLE_EQ(q.fitness_threshold_m, 0.0123);
  EXPECT_EQ(q.symmetric_poses, 12);
  EXPECT_EQ(q.seed, 99u);
  EXPECT_EQ(q.voxel_m, 0.0);
}

TEST(PerceptionParams, PartialYamlKeepsDefaults) {
  const PerceptionParams q = PerceptionParamsFromYaml("fitness_threshold_m: 0.01\n");
  EXPECT_DOUBLE_EQ(q.fitness_threshold_m, 0.01);
  EXPECT_DOUBLE_EQ(q.icp_max_distance_m, PerceptionParams{}.icp_max_distance_m);
  EXPECT_EQ(ToYaml(PerceptionParamsFromYaml("")), ToYaml(PerceptionParams{}));
}

TEST(PerceptionParams, BadInputNamesOriginAndField) {
  const auto message = [](const std::string& yaml) {
    try {
      PerceptionParamsFromYaml(yaml, "p.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("fitnes_threshold_m: 1"),
            "p.yaml: field 'fitnes_threshold_m': unknown perception parameter");
  EXPECT_NE(
      message("icp_iterations: many").find("p.yaml: field 'icp_iterations': bad value 'many'"),
      std::string::npos);
  EXPECT_NE(message("voxel_m: -1").find("field 'voxel_m'"), std::string::npos);
  EXPECT_NE(message("icp_starts: 0").find("must be > 0"), std::string::npos);
  EXPECT_NE(message("[1, 2]").find("expected a map"), std::string::npos);
  EXPECT_NE(message("min_height_m: 0.6").find("max_height_m"), std::string::npos);
  EXPECT_THROW(LoadPerceptionParams("/nonexistent/p.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace vantage::planner
