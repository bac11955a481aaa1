// The correlative search against its oracles: the branch and bound must return the exhaustive
// search's optimum on seeded random heightmap pairs, and no bound may be below the exact score of
// any candidate it covers (checked by brute force over random blocks).
#include "perception/internal/correlative_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace ingress::perception {
namespace {

constexpr double kResolution = 0.02;
constexpr double kTolerance = 0.1;

// A model heightmap of a few flat-topped boxes and a slope over a floor, with holes.
Heightmap RandomModel(std::mt19937& rng, int cols, int rows) {
  Heightmap model({-0.3, -0.2}, kResolution, cols, rows);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (unit(rng) < 0.6) model.at(col, row) = static_cast<float>(0.25 + 0.01 * col);
    }
  }
  const int boxes = 2 + static_cast<int>(rng() % 4);
  for (int b = 0; b < boxes; ++b) {
    const int c0 = static_cast<int>(rng() % cols), r0 = static_cast<int>(rng() % rows);
    const int w = 2 + static_cast<int>(rng() % 8), h = 2 + static_cast<int>(rng() % 8);
    const float height = static_cast<float>(0.1 + 1.4 * unit(rng));
    for (int row = r0; row < std::min(rows, r0 + h); ++row) {
      for (int col = c0; col < std::min(cols, c0 + w); ++col) model.at(col, row) = height;
    }
  }
  return model;
}

// A view: part of the model seen through a random transform, heights perturbed within the
// tolerance, plus clutter cells.
std::vector<ViewCell> RandomView(std::mt19937& rng, const Heightmap& model,
                                 const Transform2D& view_from_model) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  const double keep_below_col = model.cols() * (0.4 + 0.6 * unit(rng));
  std::vector<ViewCell> view;
  for (int row = 0; row < model.rows(); ++row) {
    for (int col = 0; col < model.cols(); ++col) {
      if (!model.has_data(col, row) || col > keep_below_col || unit(rng) < 0.3) continue;
      view.push_back(
          {view_from_model.Apply(model.CellCenter(col, row)), model.at(col, row) + noise(rng)});
    }
  }
  const int clutter = static_cast<int>(rng() % 40);
  for (int k = 0; k < clutter; ++k) {
    view.push_back(
        {Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5), static_cast<float>(2.0 * unit(rng))});
  }
  return view;
}

Transform2D RandomTransform(std::mt19937& rng) {
  std::uniform_real_distribution<double> offset(-0.15, 0.15), angle(-M_PI, M_PI);
  return {offset(rng), offset(rng), angle(rng)};
}

struct Instance {
  Heightmap model_heights{{0, 0}, kResolution, 0, 0};
  std::vector<ViewCell> view;
  Transform2D model_from_view;
};

Instance RandomInstance(std::uint32_t seed) {
  std::mt19937 rng(seed);
  Instance instance;
  instance.model_heights =
      RandomModel(rng, 14 + static_cast<int>(rng() % 14), 10 + static_cast<int>(rng() % 10));
  const Transform2D view_from_model = RandomTransform(rng);
  instance.view = RandomView(rng, instance.model_heights, view_from_model);
  instance.model_from_view = view_from_model.Inverse();
  return instance;
}

TEST(Transform2D, InverseAndIsometryRoundTrip) {
  const Transform2D t{0.3, -1.2, 2.5};
  const Eigen::Vector2d p(0.7, 0.1);
  EXPECT_LT((t.Inverse().Apply(t.Apply(p)) - p).norm(), 1e-12);
  const Transform2D back = Transform2D::FromIsometry(t.ToIsometry());
  EXPECT_NEAR(back.x, t.x, 1e-12);
  EXPECT_NEAR(back.y, t.y, 1e-12);
  EXPECT_NEAR(AngleDifference(back.theta, t.theta), 0, 1e-12);
  EXPECT_NEAR(AngleDifference(0.1, 2 * M_PI - 0.1), 0.2, 1e-12);
}

TEST(Downsample, TakesTheMaximumOfEachBlock) {
  Heightmap h({1, 2}, 0.01, 5, 3);
  h.at(0, 0) = 0.2f;
  h.at(1, 1) = 0.5f;
  h.at(4, 2) = 0.3f;
  const Heightmap d = Downsample(h, 2);
  ASSERT_EQ(d.cols(), 3);
  ASSERT_EQ(d.rows(), 2);
  EXPECT_DOUBLE_EQ(d.resolution(), 0.02);
  EXPECT_EQ(d.origin(), h.origin());
  EXPECT_FLOAT_EQ(d.at(0, 0), 0.5f);
  EXPECT_FALSE(d.has_data(1, 0));
  EXPECT_FLOAT_EQ(d.at(2, 1), 0.3f);
}

TEST(MatchModel, MatchingBinsHoldEveryHeightWithinTolerance) {
  const MatchModel model(Heightmap({0, 0}, kResolution, 1, 1), kTolerance, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> height(-1.0f, 5.0f), delta(-0.1f, 0.1f);
  for (int k = 0; k < 100000; ++k) {
    const float h = height(rng), m = h + delta(rng);
    if (std::abs(m - h) > kTolerance) continue;
    ASSERT_TRUE((model.MatchingBins(h) >> model.Bin(m)) & 1) << "h " << h << " m " << m;
  }
}

TEST(MatchModel, WindowMaskIsTheOrOfItsCells) {
  std::mt19937 rng(4);
  const Heightmap heights = RandomModel(rng, 23, 17);
  const MatchModel model(heights, kTolerance, 5);
  for (int level = 0; level < 5; ++level) {
    const int size = 1 << level;
    for (int row = -size - 1; row <= heights.rows(); ++row) {
      for (int col = -size - 1; col <= heights.cols(); ++col) {
        std::uint64_t expected = 0;
        for (int r = row; r < row + size; ++r) {
          for (int c = col; c < col + size; ++c) {
            if (heights.Contains(c, r) && heights.has_data(c, r)) {
              expected |= std::uint64_t{1} << model.Bin(heights.at(c, r));
            }
          }
        }
        ASSERT_EQ(model.WindowMask(level, col, row), expected)
            << "level " << level << " at " << col << ", " << row;
      }
    }
  }
}

TEST(CorrelativeMatcher, NoBoundIsBelowTheExactScoreOfAnyCandidateItCovers) {
  int blocks = 0, range_blocks = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const Instance instance = RandomInstance(seed);
    const MatchModel model(instance.model_heights, kTolerance, 7);
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(90), {}});
    std::mt19937 rng(seed + 1000);
    for (int k = 0; k < 60; ++k) {
      const int level = static_cast<int>(rng() % 5);
      const int first = static_cast<int>(rng() % 90);
      const int last = std::min(89, first + static_cast<int>(rng() % 16));
      const TranslationWindow& w = matcher.window(first);
      if (w.empty()) continue;
      const int u = w.u_min + static_cast<int>(rng() % (w.u_max - w.u_min + 1));
      const int v = w.v_min + static_cast<int>(rng() % (w.v_max - w.v_min + 1));
      const int size = 1 << level;
      int best_single = 0, best_range = 0;
      for (int j = first; j <= last; ++j) {
        for (int dv = 0; dv < size; ++dv) {
          for (int du = 0; du < size; ++du) {
            const int score = matcher.Score(j, u + du, v + dv);
            best_range = std::max(best_range, score);
            if (j == first) best_single = std::max(best_single, score);
          }
        }
      }
      ASSERT_GE(matcher.Bound(first, u, v, level), best_single) << "seed " << seed;
      ASSERT_GE(matcher.RangeBound(first, last, u, v, level), best_range)
          << "seed " << seed << " rotations " << first << ".." << last;
      ++blocks;
      range_blocks += last > first;
    }
  }
  EXPECT_GT(blocks, 2000);
  EXPECT_GT(range_blocks, 1500);
}

TEST(CorrelativeMatcher, BranchAndBoundReturnsTheExhaustiveOptimumOn200Instances) {
  int strictly_positive = 0, same_candidate = 0;
  SearchStats stats;
  std::int64_t exhaustive_candidates = 0;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const Instance instance = RandomInstance(seed);
    const BranchAndBoundOptions options{2 + static_cast<int>(seed % 3),
                                        1 << static_cast<int>(seed % 5)};
    const MatchModel model(instance.model_heights, kTolerance, options.top_level + 3);
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(24 + seed % 25), {}});
    const Candidate exhaustive = matcher.Exhaustive();
    const Candidate fast = matcher.BranchAndBound(options, std::nullopt, &stats);
    ASSERT_EQ(fast.score, exhaustive.score) << "seed " << seed;
    ASSERT_GE(fast.rotation, 0) << "seed " << seed;
    ASSERT_TRUE(matcher.window(fast.rotation).Contains(fast.u, fast.v));
    ASSERT_EQ(matcher.Score(fast.rotation, fast.u, fast.v), fast.score) << "seed " << seed;
    strictly_positive += exhaustive.score > 0;
    same_candidate += fast == exhaustive;
    for (std::size_t j = 0; j < matcher.space().angles.size(); ++j) {
      const TranslationWindow& w = matcher.window(static_cast<int>(j));
      if (!w.empty())
        exhaustive_candidates += std::int64_t{w.u_max - w.u_min + 1} * (w.v_max - w.v_min + 1);
    }
  }
  EXPECT_EQ(strictly_positive, 200);
  // Ties aside, the candidates are the same; and the search looks at far fewer of them.
  EXPECT_GT(same_candidate, 150);
  EXPECT_LT(stats.leaves + stats.bounds, exhaustive_candidates / 10);
}

TEST(CorrelativeMatcher, BranchAndBoundHonoursAnExclusionLikeTheExhaustiveSearch) {
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const Instance instance = RandomInstance(seed + 500);
    const MatchModel model(instance.model_heights, kTolerance, 6);
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(36), {}});
    const Candidate best = matcher.BranchAndBound({3, 4});
    const PeakExclusion exclusion{matcher.space().angles[best.rotation], best.u, best.v, 0.35, 6};
    const Candidate exhaustive = matcher.Exhaustive(exclusion);
    const Candidate fast = matcher.BranchAndBound({3, 4}, exclusion);
    ASSERT_EQ(fast.score, exhaustive.score) << "seed " << seed;
    ASSERT_LE(fast.score, best.score);
    if (fast.rotation >= 0) {
      const bool near = std::abs(AngleDifference(matcher.space().angles[fast.rotation],
                                                 exclusion.angle)) < exclusion.max_angle &&
                        std::hypot(fast.u - best.u, fast.v - best.v) < exclusion.max_cells;
      EXPECT_FALSE(near) << "seed " << seed;
    }
  }
}

// The second peak's search starts from the first search's roots: the same candidates as a search
// that bounds its roots itself, with no root bounded twice.
TEST(CorrelativeMatcher, SharedRootsGiveTheSameCandidatesWithoutBoundingTheRootsAgain) {
  int seconds = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const Instance instance = RandomInstance(seed + 900);
    const MatchModel model(instance.model_heights, kTolerance, 6);
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(36), {}});
    SearchStats root_stats;
    const SearchRoots roots = matcher.Roots(3, 4, &root_stats);
    ASSERT_GT(root_stats.bounds, 0);
    SearchStats alone, shared;
    const Candidate best = matcher.BranchAndBound({3, 4}, std::nullopt, &alone);
    ASSERT_EQ(matcher.BranchAndBound({3, 4}, std::nullopt, &shared, &roots), best);
    EXPECT_EQ(shared.bounds, alone.bounds - root_stats.bounds);
    EXPECT_EQ(shared.leaves, alone.leaves);
    const PeakExclusion exclusion{matcher.space().angles[best.rotation], best.u, best.v, 0.35, 6};
    for (const int floor : {0, (best.score * 9) / 10}) {
      const Candidate second = matcher.BranchAndBound({3, 4, floor}, exclusion);
      ASSERT_EQ(matcher.BranchAndBound({3, 4, floor}, exclusion, nullptr, &roots), second)
          << "seed " << seed << " floor " << floor;
      seconds += second.rotation >= 0;
    }
  }
  EXPECT_GE(seconds, 60);  // every floor-0 search found one
}

TEST(CorrelativeMatcher, AFloorFindsTheSameOptimumWhenItIsAboveTheFloorAndNoneBelow) {
  int above = 0, below = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const Instance instance = RandomInstance(seed + 700);
    const MatchModel model(instance.model_heights, kTolerance, 6);
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(36), {}});
    const Candidate best = matcher.Exhaustive();
    const PeakExclusion exclusion{matcher.space().angles[best.rotation], best.u, best.v, 0.35, 6};
    const Candidate second = matcher.Exhaustive(exclusion);
    // Floors on both sides of the second peak's score, and at it (strictly above is required).
    for (const int floor : {second.score - 1, second.score, (best.score * 9) / 10}) {
      const Candidate exhaustive = matcher.Exhaustive(exclusion, floor);
      const Candidate fast = matcher.BranchAndBound({3, 4, floor}, exclusion);
      ASSERT_EQ(fast.score, exhaustive.score) << "seed " << seed << " floor " << floor;
      if (second.score > floor) {
        ASSERT_EQ(fast.score, second.score) << "seed " << seed;
        ++above;
      } else {
        ASSERT_EQ(fast.rotation, -1) << "seed " << seed;
        ASSERT_EQ(fast.score, 0) << "seed " << seed;
        ++below;
      }
    }
  }
  EXPECT_GE(above, 60);
  EXPECT_GE(below, 60);
}

TEST(CorrelativeMatcher, RecoversTheTransformAViewWasMadeWith) {
  int recovered = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const Instance instance = RandomInstance(seed + 900);
    const MatchModel model(instance.model_heights, kTolerance, 7);
    // Rotations 1 deg apart: the farthest cell of these small views moves under one cell.
    const CorrelativeMatcher matcher(model, instance.view,
                                     {Centroid(instance.view), FullTurn(360), {}});
    const Transform2D found = matcher.TransformOf(matcher.BranchAndBound({4, 16}));
    const Eigen::Vector2d probe = Centroid(instance.view);
    const double position_error =
        (found.Apply(probe) - instance.model_from_view.Apply(probe)).norm();
    const double angle_error =
        std::abs(AngleDifference(found.theta, instance.model_from_view.theta));
    // An angle is only as sharp as the cells it moves: what matters is how far the view's
    // farthest cell ends up from where it belongs.
    double extent = 0;
    for (const ViewCell& cell : instance.view)
      extent = std::max(extent, (cell.centre - probe).norm());
    recovered += position_error < 1.5 * kResolution && angle_error * extent < 1.5 * kResolution;
  }
  EXPECT_GE(recovered, 28);
}

TEST(CorrelativeMatcher, AnEmptyViewHasNoCandidate) {
  std::mt19937 rng(1);
  const MatchModel model(RandomModel(rng, 10, 10), kTolerance, 4);
  const CorrelativeMatcher matcher(model, {}, {Eigen::Vector2d::Zero(), FullTurn(8), {}});
  EXPECT_EQ(matcher.Exhaustive().rotation, -1);
  EXPECT_EQ(matcher.BranchAndBound({2, 4}).rotation, -1);
}

TEST(CorrelativeMatcher, GivenWindowsLimitTheTranslations) {
  const Instance instance = RandomInstance(77);
  const MatchModel model(instance.model_heights, kTolerance, 5);
  SearchSpace space{Centroid(instance.view), FullTurn(12), {}};
  space.windows.assign(12, TranslationWindow{-2, 3, 0, 1});
  const CorrelativeMatcher matcher(model, instance.view, space);
  const Candidate exhaustive = matcher.Exhaustive();
  const Candidate fast = matcher.BranchAndBound({2, 4});
  EXPECT_EQ(fast.score, exhaustive.score);
  EXPECT_TRUE(TranslationWindow({-2, 3, 0, 1}).Contains(fast.u, fast.v));
}

}  // namespace
}  // namespace ingress::perception
