// The one spatial grid, cross-checked against brute force on seeded random data in every
// layout (fixed cell, coarsened cells with empty-shell distances, reach mask).
#include "common/point_grid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/common/random_points.h"

namespace vantage::common {
namespace {

std::vector<PointGridOptions> Layouts() {
  return {PointGridOptions{}, PointGridOptions{.max_cells = 2.0e6, .empty_shells = true},
          PointGridOptions{.max_cells = 500.0},
          PointGridOptions{.reach_m = 0.05, .empty_shells = true}};
}

using vantage::testing::RandomPoints;

// (Each layout with fewer trials than one layout had alone: the four cover as many.)
TEST(PointGrid, MatchesBruteForceInEveryLayout) {
  for (const PointGridOptions& options : Layouts()) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    std::vector<Eigen::Vector3d> points(700);
    for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
    std::vector<std::uint8_t> mask(points.size());
    for (auto& m : mask) m = rng() % 3 != 0;
    const PointGrid grid(points, 0.01, options);
    for (int trial = 0; trial < 600; ++trial) {
      // Some queries outside the points' box.
      const Eigen::Vector3d q(1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng));
      const double r = 0.05 * (trial % 4 + 1) / 4.0;
      // Brute force, masked and unmasked.
      for (const std::uint8_t* m : {static_cast<const std::uint8_t*>(nullptr),
                                    static_cast<const std::uint8_t*>(mask.data())}) {
        int best = -1;
        double best_d = r;
        for (size_t i = 0; i < points.size(); ++i) {
          if (m != nullptr && !m[i]) continue;
          const double d = (points[i] - q).norm();
          if (d <= best_d && (best < 0 || d < best_d)) {
            best = static_cast<int>(i);
            best_d = d;
          }
        }
        const PointGrid::Hit hit = grid.Nearest(q, r, m);
        ASSERT_EQ(hit.index, best);
        if (best >= 0) {
          EXPECT_NEAR(hit.distance_m, best_d, 1e-15);
        }
      }
      // k nearest.
      std::vector<std::pair<double, int>> all;
      for (size_t i = 0; i < points.size(); ++i) {
        const double d = (points[i] - q).norm();
        if (d <= r) all.emplace_back(d, static_cast<int>(i));
      }
      std::sort(all.begin(), all.end());
      PointGrid::Hit hits[4];
      const int k = grid.KNearest(q, r, 4, hits);
      ASSERT_EQ(k, std::min<int>(4, static_cast<int>(all.size())));
      for (int j = 0; j < k; ++j) {
        EXPECT_EQ(hits[j].index, all[j].second);
        EXPECT_NEAR(hits[j].distance_m, all[j].first, 1e-15);
      }
      ASSERT_EQ(grid.CountWithin(q, r), static_cast<int>(all.size()));
    }
  }
}

// Clumps far apart leave most cells many shells from any point: the searches that start past
// the empty shells (and give up at once beyond the radius) must still match brute force.
TEST(PointGrid, SparseClumpsMatchBruteForceInEveryLayout) {
  for (const PointGridOptions& options : Layouts()) {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 0.01);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    const Eigen::Vector3d centres[] = {{-0.25, -0.2, 0.0}, {0.2, 0.25, 0.1}, {0.0, 0.0, -0.2}};
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 300; ++i) {
      points.push_back(centres[i % 3] + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    }
    const PointGrid grid(points, 0.005, options);
    for (int trial = 0; trial < 900; ++trial) {
      const Eigen::Vector3d q(u(rng), u(rng), u(rng));
      const double r = 0.02 + 0.4 * (trial % 5) / 4.0;
      int best = -1;
      double best_d = r;
      for (size_t i = 0; i < points.size(); ++i) {
        const double d = (points[i] - q).norm();
        if (d <= best_d && (best < 0 || d < best_d)) {
          best = static_cast<int>(i);
          best_d = d;
        }
      }
      const PointGrid::Hit hit = grid.Nearest(q, r);
      ASSERT_EQ(hit.index, best) << "trial " << trial;
      ASSERT_EQ(grid.AnyWithin(q, r), best >= 0) << "trial " << trial;
      // Radii that end just short of and just past the nearest point.
      if (best >= 0 && best_d > 1e-6) {
        EXPECT_FALSE(grid.AnyWithin(q, best_d * (1.0 - 1e-9))) << "trial " << trial;
        EXPECT_TRUE(grid.AnyWithin(q, best_d * (1.0 + 1e-9))) << "trial " << trial;
      }
      PointGrid::Hit hits[3];
      std::vector<std::pair<double, int>> all;
      for (size_t i = 0; i < points.size(); ++i) {
        const double d = (points[i] - q).norm();
        if (d <= r) all.emplace_back(d, static_cast<int>(i));
      }
      std::sort(all.begin(), all.end());
      const int k = grid.KNearest(q, r, 3, hits);
      ASSERT_EQ(k, std::min<int>(3, static_cast<int>(all.size())));
      for (int j = 0; j < k; ++j) EXPECT_EQ(hits[j].index, all[j].second);
    }
  }
}

// Many masks in one search: for each bit, the same squared distance as Nearest with that mask
// alone (bit-identical), and nothing for a bit whose points are all out of range.
TEST(PointGrid, NearestPerBitIsNearestPerMask) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> points(600);
  for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  constexpr int kBits = 64;
  std::vector<std::uint64_t> bits(points.size(), 0);
  std::vector<std::vector<std::uint8_t>> masks(kBits, std::vector<std::uint8_t>(points.size(), 0));
  for (size_t i = 0; i < points.size(); ++i) {
    for (int b = 0; b < kBits; ++b) {
      // Sparser masks for higher bits, down to a handful of points.
      if (rng() % (2 + b) == 0) {
        bits[i] |= std::uint64_t{1} << b;
        masks[b][i] = 1;
      }
    }
  }
  const PointGrid grid(points, 0.004);
  int found = 0, missing = 0, all_found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double spread = trial % 4 == 0 ? 1.3 : 0.9;  // some queries outside the box
    const Eigen::Vector3d q(spread * u(rng), spread * u(rng), spread * u(rng));
    const double r = 0.012 * (trial % 3 + 1);
    // All bits, random ones, or a few dense ones (which are all found, so the search narrows).
    const std::uint64_t want = trial % 5 == 0   ? ~std::uint64_t{0}
                               : trial % 5 == 1 ? rng()
                                                : (rng() & 0xff) | 1;
    double best_d2[kBits];
    const std::uint64_t got = grid.NearestPerBit(q, r, bits.data(), want, best_d2);
    EXPECT_EQ(got & ~want, 0u);
    if (got == want) ++all_found;
    for (int b = 0; b < kBits; ++b) {
      if (!((want >> b) & 1)) continue;
      const PointGrid::Hit hit = grid.Nearest(q, r, masks[b].data());
      ASSERT_EQ((got >> b) & 1, hit.index >= 0 ? 1u : 0u) << trial << " bit " << b;
      if (hit.index >= 0) {
        EXPECT_EQ(std::sqrt(best_d2[b]), hit.distance_m);
        ++found;
      } else {
        ++missing;
      }
    }
  }
  // Both outcomes occur often.
  EXPECT_GT(found, 1000) << missing;
  EXPECT_GT(missing, 1000) << found;
  EXPECT_GT(all_found, 50);
}

TEST(PointGrid, EmptyAndNonFinite) {
  const PointGrid empty({}, 0.01);
  EXPECT_EQ(empty.Nearest({0, 0, 0}, 0.01).index, -1);
  EXPECT_FALSE(empty.AnyWithin({0, 0, 0}, 1.0));
  const PointGrid one({Eigen::Vector3d(0, 0, 0)}, 0.01);
  EXPECT_EQ(one.Nearest({0.005, 0, 0}, 0.01).index, 0);
  EXPECT_EQ(one.Nearest({0.02, 0, 0}, 0.01).index, -1);
  EXPECT_EQ(one.Nearest({std::nan(""), 0, 0}, 0.01).index, -1);
  // Radii larger than the cell size search further shells.
  EXPECT_EQ(one.Nearest({0.015, 0, 0}, 1.0).index, 0);
  EXPECT_NEAR(one.Nearest({0.3, 0.4, 0}, 1.0).distance_m, 0.5, 1e-15);
  EXPECT_EQ(one.Nearest({0.3, 0.4, 0}, 0.49).index, -1);
}

// A subnormal cell (its inverse is infinite) or points whose span exceeds a double made the cell
// counts infinite or NaN before they were converted to int, or the cell-growing loop endless:
// ShapeGrid refuses such values naming them, a grid's cell is raised to kMinGridCellM, and a
// grid over points ±1e308 apart is refused.
TEST(PointGrid, CellsAndExtentsBeyondADouble) {
  EXPECT_THROW(ShapeGrid(Eigen::Vector3d::Constant(1.0), 1e-320), std::invalid_argument);
  EXPECT_THROW(ShapeGrid(Eigen::Vector3d(HUGE_VAL, 0, 0), 0.01), std::invalid_argument);
  EXPECT_THROW(ShapeGrid(Eigen::Vector3d(std::nan(""), 0, 0), 0.01), std::invalid_argument);
  EXPECT_THROW(ShapeGrid(Eigen::Vector3d::Constant(1.0), 0.01, 0.0), std::invalid_argument);
  try {
    ShapeGrid(Eigen::Vector3d::Constant(1.0), std::nan(""));
    ADD_FAILURE() << "a NaN cell was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cell_m"), std::string::npos) << e.what();
  }
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {3e-9, 0, 0}};
  for (const PointGridOptions& options : Layouts()) {
    const PointGrid tiny(points, 1e-320, options);
    EXPECT_GE(tiny.cell_m(), kMinGridCellM);
    EXPECT_EQ(tiny.Nearest({3e-9, 0, 0}, 0.0).index, 1);
    EXPECT_EQ(tiny.Nearest({-1e-300, 0, 0}, 1.0).index, 0);
    const PointGrid single({{1, 2, 3}}, 1e-320, options);
    EXPECT_EQ(single.Nearest({1, 2, 3}, 0.0).index, 0);
    try {
      const PointGrid grid({{-1e308, 0, 0}, {1e308, 0, 0}}, 0.01, options);
      ADD_FAILURE() << "a span past a double was accepted, grid cell " << grid.cell_m();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("extent"), std::string::npos) << e.what();
    }
  }
  // A huge but finite span still indexes and answers exactly.
  const PointGrid wide({{0, 0, 0}, {1e300, 0, 0}}, 1e-4);
  EXPECT_EQ(wide.Nearest({9e299, 0, 0}, 2e299).index, 1);
  EXPECT_EQ(wide.Nearest({1e299, 0, 0}, 2e299).index, 0);
  // Non-finite queries and radii find nothing and visit nothing.
  int visits = 0;
  wide.ForEachWithin({std::nan(""), 0, 0}, 1.0, [&](int, double) { ++visits; });
  wide.ForEachWithin({0, 0, 0}, std::nan(""), [&](int, double) { ++visits; });
  EXPECT_EQ(visits, 0);
}

// Queries from far outside the grid with radii of many cells: the cell index of a query 1e12 m
// away overflowed an int, and a cap of 10^6 shells missed points more shells away than that.
TEST(PointGrid, FarQueriesAndLongGridsMatchBruteForce) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {0.5, 0.2, 0.1}, {1.0, 0, 0}};
  for (const PointGridOptions& options : Layouts()) {
    const PointGrid grid(points, 0.01, options);
    for (const Eigen::Vector3d& q :
         {Eigen::Vector3d(1e12, 0, 0), Eigen::Vector3d(-3e11, 2e11, 1e9),
          Eigen::Vector3d(0.7, -5e10, 0), Eigen::Vector3d(0.4, 0.1, 3.0)}) {
      int best = -1;
      double best_d2 = HUGE_VAL;
      for (int i = 0; i < 3; ++i) {
        const double d2 = (points[i] - q).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = i;
        }
      }
      const double best_d = std::sqrt(best_d2);
      const PointGrid::Hit hit = grid.Nearest(q, 2e12);
      EXPECT_EQ(hit.index, best) << q.transpose();
      EXPECT_DOUBLE_EQ(hit.distance_m, best_d) << q.transpose();
      EXPECT_TRUE(grid.AnyWithin(q, 2e12));
      EXPECT_FALSE(grid.AnyWithin(q, best_d * 0.999));
      EXPECT_EQ(grid.CountWithin(q, 2e12), 3);
    }
  }
  // About 2 million cells along x: from one end, the other is ~2·10^6 shells away.
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {199.99, 0, 0}};
  const PointGrid long_grid(line, 1e-4);
  ASSERT_LT(long_grid.cell_m(), 2e-4) << "the grid was coarsened; the test needs many shells";
  const std::uint8_t only_far[] = {0, 1};
  EXPECT_EQ(long_grid.Nearest({0, 0, 0}, 300.0, only_far).index, 1);
  PointGrid::Hit hits[2];
  ASSERT_EQ(long_grid.KNearest({-1, 0, 0}, 300.0, 2, hits), 2);
  EXPECT_EQ(hits[1].index, 1);
}

TEST(PointGrid, NearestAndRadiusSearchEqualBruteForce) {
  const auto points = RandomPoints(3000, 0.2, 1);
  const auto queries = RandomPoints(500, 0.25, 2);
  for (const double cell : {0.004, 0.01, 0.05}) {
    const PointGrid grid(points, cell);
    for (const auto& q : queries) {
      for (const double r : {0.003, 0.012, 0.04}) {
        int brute = -1;
        double brute_d = r;
        std::vector<int> within;
        for (int i = 0; i < static_cast<int>(points.size()); ++i) {
          const double d = (points[i] - q).norm();
          if (d < brute_d || (d == brute_d && brute < 0)) {
            brute_d = d;
            brute = i;
          }
          if (d <= r) within.push_back(i);
        }
        const PointGrid::Hit got = grid.Nearest(q, r);
        ASSERT_EQ(got.index, brute) << "cell " << cell << " r " << r;
        if (got.index >= 0) {
          EXPECT_DOUBLE_EQ(got.distance_m, brute_d);
        }
        std::vector<int> found;
        grid.ForEachWithin(q, r, [&](int i, double) { found.push_back(i); });
        std::sort(found.begin(), found.end());
        EXPECT_EQ(found, within);
      }
    }
  }
}

TEST(PointGrid, SparseFallbackForHugeExtents) {
  // Two points 10 km apart with 1 mm cells: far more cells than the dense limit.
  const PointGrid grid({{0, 0, 0}, {10000, 0, 0}, {0.0005, 0, 0}}, 0.001);
  const PointGrid::Hit far = grid.Nearest({10000.0002, 0, 0}, 0.01);
  EXPECT_EQ(far.index, 1);
  EXPECT_NEAR(far.distance_m, 0.0002, 1e-9);
  EXPECT_EQ(grid.Nearest({0.0004, 0, 0}, 0.01).index, 2);
  EXPECT_EQ(grid.Nearest({5000, 0, 0}, 0.01).index, -1);
  EXPECT_EQ(grid.CountWithin({0.0002, 0, 0}, 0.01), 2);
}

// Exact ties go to the lower index, whatever the cells.
TEST(PointGrid, TiesGoToTheLowerIndex) {
  const std::vector<Eigen::Vector3d> points = {{0.01, 0, 0}, {-0.01, 0, 0}, {0.01, 0, 0}};
  for (const PointGridOptions& options : Layouts()) {
    const PointGrid grid(points, 0.004, options);
    EXPECT_EQ(grid.Nearest({0, 0, 0}, 0.05).index, 0);
    EXPECT_EQ(grid.Nearest({0.02, 0, 0}, 0.05).index, 0);
    PointGrid::Hit hits[3];
    ASSERT_EQ(grid.KNearest({0.02, 0, 0}, 0.05, 3, hits), 3);
    EXPECT_EQ(hits[0].index, 0);
    EXPECT_EQ(hits[1].index, 2);
    EXPECT_EQ(hits[2].index, 1);
  }
}

// A box turned about z: a point inside it, one inside its axis-aligned bounds but outside it.
TEST(PointGrid, AnyInBoxTestsTheTurnedBox) {
  const Eigen::Isometry3d X_GB(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d lo(-0.01, -0.1, -0.01), hi(0.01, 0.1, 0.01);
  const PointGrid inside({{-0.05, 0.05, 0.0}}, 0.01);
  const PointGrid corner({{0.06, 0.06, 0.0}}, 0.01);
  EXPECT_TRUE(inside.AnyInBox(X_GB, lo, hi));
  EXPECT_FALSE(corner.AnyInBox(X_GB, lo, hi));
  const auto points = RandomPoints(2000, 0.2, 9);
  const PointGrid grid(points, 0.02);
  const Eigen::Isometry3d X_inv = X_GB.inverse();
  bool brute = false;
  for (const auto& p : points) {
    const Eigen::Vector3d b = X_inv * p;
    brute = brute || ((b.array() >= lo.array()).all() && (b.array() <= hi.array()).all());
  }
  EXPECT_EQ(grid.AnyInBox(X_GB, lo, hi), brute);
}

}  // namespace
}  // namespace vantage::common
