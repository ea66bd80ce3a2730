// The retry policy of `geode mesh` (cli/retry_policy.h): its table tried in order, flat_top once
// per size before finer, finer at most max_finer times in all, no retry after one that was not
// better, polish once for a valid mesh below 0.2, nothing without a Geode volume, and no size
// change with --size.
#include <gtest/gtest.h>

#include "cli/retry_policy.h"

namespace geode::cli {
namespace {

RunOutcome invalid_at(double H, bool best_fit = true) {
  RunOutcome o;
  o.size = H;
  o.geode = true;
  o.invalid = 5;
  o.best_fit_map = best_fit;
  return o;
}

RunOutcome failed_at(double H, bool geode = true) {
  RunOutcome o;
  o.size = H;
  o.failed = true;
  o.geode = geode;
  return o;
}

TEST(RetryPolicy, InvalidMeshTriesFlatTopThenFinerAtEachSize) {
  RetryPolicy p;
  double H = 10.0;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p.next(invalid_at(H)), RetryStrategy::kFlatTop) << "size " << H;
    EXPECT_DOUBLE_EQ(p.size_for(RetryStrategy::kFlatTop, H), H);
    // The best-fit run was kept (fewer invalid): flat_top is not tried again at this size.
    EXPECT_EQ(p.next(invalid_at(H)), RetryStrategy::kFiner) << "size " << H;
    H = p.size_for(RetryStrategy::kFiner, H);
  }
  EXPECT_DOUBLE_EQ(H, 10.0 / (1.25 * 1.25 * 1.25));
  EXPECT_EQ(p.finer_used(), 3);
  EXPECT_EQ(p.next(invalid_at(H)), RetryStrategy::kFlatTop);  // flat_top still once at a new size
  EXPECT_EQ(p.next(invalid_at(H)), RetryStrategy::kNone);     // finer used up
}

TEST(RetryPolicy, RetriesStopAtTheFirstFinerThatIsNotBetter) {
  // pocket_block.stp --hexes 20000 made 8 meshes, none better than the first.
  RetryPolicy p;
  EXPECT_EQ(p.next(invalid_at(10.0)), RetryStrategy::kFlatTop);
  p.retried(RetryStrategy::kFlatTop, false);  // flat_top worse: the finer retry still follows
  EXPECT_EQ(p.next(invalid_at(10.0)), RetryStrategy::kFiner);
  p.retried(RetryStrategy::kFiner, true);  // kept: go on
  EXPECT_EQ(p.next(invalid_at(8.0)), RetryStrategy::kFlatTop);
  p.retried(RetryStrategy::kFlatTop, true);
  EXPECT_EQ(p.next(invalid_at(8.0, false)), RetryStrategy::kFiner);
  p.retried(RetryStrategy::kFiner, false);  // not better than the best so far: stop
  EXPECT_EQ(p.next(invalid_at(6.4)), RetryStrategy::kNone);
  EXPECT_EQ(p.next(failed_at(6.4)), RetryStrategy::kNone);
  RunOutcome valid = invalid_at(8.0, false);  // the kept run is valid below the bound: polish
  valid.invalid = 0;
  valid.min_sj = 0.1;
  EXPECT_EQ(p.next(valid), RetryStrategy::kPolish);
}

TEST(RetryPolicy, FlatTopRunKeptGoesFiner) {
  RetryPolicy p;
  EXPECT_EQ(p.next(invalid_at(8.0)), RetryStrategy::kFlatTop);
  EXPECT_EQ(p.next(invalid_at(8.0, false)), RetryStrategy::kFiner);
}

TEST(RetryPolicy, FailuresAndInvalidMeshesShareTheFinerBudget) {
  RetryPolicy p;
  EXPECT_EQ(p.next(failed_at(20.0)), RetryStrategy::kFiner);  // a failed run is never flat_top
  EXPECT_EQ(p.next(failed_at(16.0)), RetryStrategy::kFiner);
  EXPECT_EQ(p.next(invalid_at(12.8)), RetryStrategy::kFlatTop);
  EXPECT_EQ(p.next(invalid_at(12.8)), RetryStrategy::kFiner);
  EXPECT_EQ(p.next(failed_at(10.24)), RetryStrategy::kNone);
}

TEST(RetryPolicy, NothingWithoutGeodeOrWithoutInvalidHexes) {
  RetryPolicy p;
  EXPECT_EQ(p.next(failed_at(5.0, false)), RetryStrategy::kNone);  // map/sweep: rerouted instead
  RunOutcome ok = invalid_at(5.0);
  ok.invalid = 0;
  EXPECT_EQ(p.next(ok), RetryStrategy::kNone);
  RunOutcome toolbox = invalid_at(5.0);
  toolbox.geode = false;
  EXPECT_EQ(p.next(toolbox), RetryStrategy::kNone);
  EXPECT_EQ(p.finer_used(), 0);
}

TEST(RetryPolicy, ValidMeshBelowTheBoundIsPolishedOnce) {
  RetryPolicy p;
  EXPECT_EQ(p.next(invalid_at(10.0)), RetryStrategy::kFlatTop);
  EXPECT_EQ(p.next(invalid_at(10.0)), RetryStrategy::kFiner);
  RunOutcome valid = invalid_at(8.0);
  valid.invalid = 0;
  valid.min_sj = 0.181;
  EXPECT_EQ(p.next(valid), RetryStrategy::kPolish);
  EXPECT_DOUBLE_EQ(p.size_for(RetryStrategy::kPolish, 8.0), 8.0);
  EXPECT_EQ(p.next(valid), RetryStrategy::kNone);  // once
  RetryPolicy q;
  valid.min_sj = 0.2;  // at the bound: nothing to do
  EXPECT_EQ(q.next(valid), RetryStrategy::kNone);
  valid.min_sj = 0.1;
  valid.geode = false;  // map and sweep meshes are not polished
  EXPECT_EQ(q.next(valid), RetryStrategy::kNone);
}

TEST(RetryPolicy, SizeGivenKeepsItsSize) {
  RetryPolicyOptions o;
  o.size_free = false;  // --size
  RetryPolicy p(o);
  EXPECT_EQ(p.next(invalid_at(3.0)), RetryStrategy::kFlatTop);
  EXPECT_EQ(p.next(invalid_at(3.0)), RetryStrategy::kNone);
  EXPECT_EQ(p.next(failed_at(3.0)), RetryStrategy::kNone);
}

TEST(RetryPolicy, BestAttemptIsFewestInvalidThenHighestMin) {
  RunOutcome a = invalid_at(10.0), b = invalid_at(8.0);
  a.invalid = 10;
  b.invalid = 17;  // finer but worse: square_duct --scheme geode
  EXPECT_TRUE(better_attempt(a, b));
  EXPECT_FALSE(better_attempt(b, a));
  b.invalid = 10;
  a.min_sj = -0.2;
  b.min_sj = -0.1;
  EXPECT_TRUE(better_attempt(b, a));
  EXPECT_FALSE(better_attempt(a, a));  // a tie keeps the run already kept
  RunOutcome valid = b;
  valid.invalid = 0;
  valid.min_sj = 0.01;
  EXPECT_TRUE(better_attempt(valid, a));
}

TEST(RetryPolicy, FinerAfterAWorseAttemptStepsFromTheAttemptedSize) {
  // H 10 invalid (kept), flat_top at 10 worse, finer to 8 worse (10 still kept): the next finer
  // goes on from 8, the attempted size, not from the kept 10.
  RetryPolicy p;
  EXPECT_EQ(p.next(invalid_at(10.0)), RetryStrategy::kFlatTop);
  EXPECT_EQ(p.next(invalid_at(10.0, false)), RetryStrategy::kFiner);
  const double h1 = p.size_for(RetryStrategy::kFiner, 10.0);
  EXPECT_EQ(p.next(invalid_at(h1)), RetryStrategy::kFlatTop);  // a new size: flat_top again
  EXPECT_EQ(p.next(invalid_at(h1, false)), RetryStrategy::kFiner);
  EXPECT_DOUBLE_EQ(p.size_for(RetryStrategy::kFiner, h1), 10.0 / (1.25 * 1.25));
}

TEST(RetryPolicy, AttemptsAreReportedInOrder) {
  std::vector<RetryAttempt> at(2);
  at[0].strategy = RetryStrategy::kFlatTop;
  at[0].cause = "4 hexes invalid after improvement";
  at[0].from_size = at[0].size = 10.0;
  at[0].outcome = "2 invalid";
  at[0].hexes = 900;
  at[0].kept = true;
  at[1].strategy = RetryStrategy::kFiner;
  at[1].from_size = 10.0;
  at[1].size = 8.0;
  at[1].outcome = "valid";
  const nlohmann::json j = retries_json(at);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["strategy"], "flat_top");
  EXPECT_EQ(j[0]["hexes"].get<long>(), 900);
  EXPECT_TRUE(j[0]["kept"].get<bool>());
  EXPECT_EQ(j[1]["strategy"], "finer");
  EXPECT_DOUBLE_EQ(j[1]["size"].get<double>(), 8.0);
  EXPECT_EQ(j[1]["outcome"], "valid");
}

}  // namespace
}  // namespace geode::cli
