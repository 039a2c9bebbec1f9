#pragma once
// What the campaign library's tests share: a greedy + bfs spec over a seed range, and a fixture
// giving each test a fresh temporary directory of its own (removed afterwards).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/campaign/campaign.h"

namespace vantage::sim::testing {

inline CampaignSpec TwoPolicySpec(long long first, long long last) {
  CampaignSpec spec;
  spec.seeds = {first, last};
  spec.policies = {"greedy", "bfs"};
  spec.objects = {4, 10};
  return spec;
}

/// root_: /tmp/vantage_campaign_PID_TESTNAME, empty at the start of each test.
class CampaignDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("vantage_campaign_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_;
};

}  // namespace vantage::sim::testing
