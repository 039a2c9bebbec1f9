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
  EXPECT_NE(message("icp_starts: 0").find("must be finite and lie in (0, 1000]"),
            std::string::npos);
  EXPECT_NE(message("[1, 2]").find("expected a map"), std::string::npos);
  EXPECT_NE(message("min_height_m: 0.6").find("max_height_m"), std::string::npos);
  EXPECT_THROW(LoadPerceptionParams("/nonexistent/p.yaml"), std::runtime_error);
}

// Before: NaN passed every "must be > 0" check (comparisons with NaN are false), infinity and
// huge iteration counts were accepted (table_ransac_iterations: 1e9 grew to 23 GB resident; a
// huge symmetric_poses ended in std::bad_alloc).
TEST(PerceptionParams, RefusesNonFiniteAndUnboundedValues) {
  const auto message = [](const std::string& yaml) {
    try {
      PerceptionParamsFromYaml(yaml, "p.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("voxel_m: .nan"),
            "p.yaml: field 'voxel_m': bad value '.nan': must be finite and lie in [0, 1]");
  EXPECT_EQ(message("fitness_threshold_m: .inf"),
            "p.yaml: field 'fitness_threshold_m': bad value '.inf': must be finite and lie in "
            "(0, 10]");
  EXPECT_EQ(message("normal_radius_m: -.inf").substr(0, 34), "p.yaml: field 'normal_radius_m': b");
  EXPECT_EQ(message("table_ransac_iterations: 1000000000"),
            "p.yaml: field 'table_ransac_iterations': bad value '1000000000': must be finite and "
            "lie in (0, 100000]");
  EXPECT_EQ(message("symmetric_poses: 2000000000"),
            "p.yaml: field 'symmetric_poses': bad value '2000000000': must be finite and lie in "
            "(0, 360]");
  EXPECT_NE(message("sac_iterations: 100001").find("(0, 100000]"), std::string::npos);
  EXPECT_NE(message("threads: 100000").find("(0, 256]"), std::string::npos);
  EXPECT_NE(message("table_max_tilt_deg: 91").find("(0, 90]"), std::string::npos);
  EXPECT_NE(message("icp_starts: [1]").find("not an integer"), std::string::npos);
  // The bounds themselves are accepted.
  EXPECT_EQ(PerceptionParamsFromYaml("table_ransac_iterations: 100000\nsymmetric_poses: 360\n")
                .symmetric_poses,
            360);
}

}  // namespace
}  // namespace vantage::planner
