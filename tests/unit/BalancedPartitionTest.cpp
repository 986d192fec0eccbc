// BalancedPartition: every index once whatever the cuts, the serial answer of firstWhere, and cuts that
// move towards equal times when the work is uneven over the indices.
#include "landslide/BalancedPartition.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <vector>

namespace landslide {
namespace {

class BalancedPartitionTest : public ::testing::Test {
 protected:
  void SetUp() override { saved_ = omp_get_max_threads(); }
  void TearDown() override { omp_set_num_threads(saved_); }
  int saved_ = 1;
};

TEST_F(BalancedPartitionTest, EveryIndexOnceWhateverTheTeamAndTheCuts) {
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    BalancedPartition cuts;
    for (std::size_t n : {0u, 1u, 5u, 12u, 1000u}) {
      for (int run = 0; run < 20; ++run) {  // the cuts move between runs
        std::vector<std::atomic<int>> visits(n + 3);
        cuts.parallelFor(3, n + 3, [&](std::size_t i) {
          // Uneven work, so that the cuts do move.
          volatile double x = 0.0;
          for (std::size_t k = 0; k < (i < n / 2 ? 200u : 10u); ++k) x = x + std::sqrt(static_cast<double>(k));
          ++visits[i];
        });
        for (std::size_t i = 0; i < n + 3; ++i) ASSERT_EQ(visits[i].load(), i < 3 ? 0 : 1) << "index " << i;
      }
    }
  }
}

TEST_F(BalancedPartitionTest, FirstWhereIsTheSerialAnswerAndTestsEveryIndex) {
  omp_set_num_threads(2);
  BalancedPartition cuts;
  const std::size_t n = 997;
  for (std::size_t fail_at : {0ul, 1ul, 400ul, 498ul, 499ul, 996ul, 997ul}) {
    std::vector<std::atomic<int>> tested(n);
    const std::size_t first = cuts.firstWhere(0, n, [&](std::size_t i) {
      ++tested[i];
      return i >= fail_at && i % 3 != 2;  // fails from fail_at on, skipping some
    });
    std::size_t expected = n;
    for (std::size_t i = 0; i < n; ++i)
      if (i >= fail_at && i % 3 != 2) {
        expected = i;
        break;
      }
    EXPECT_EQ(first, expected) << "failing from " << fail_at;
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(tested[i].load(), 1) << "index " << i;
  }
}

TEST_F(BalancedPartitionTest, CutsMoveTowardsEqualTimes) {
  omp_set_num_threads(2);
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "one thread: nothing to balance";
  // The first half of the indices costs three times the second: equal times put the cut at a third.
  BalancedPartition cuts;
  const std::size_t n = 3000;
  for (int run = 0; run < 40; ++run)
    cuts.parallelFor(0, n, [&](std::size_t i) {
      volatile double x = 0.0;
      for (int k = 0; k < (i < n / 2 ? 600 : 200); ++k) x = x + std::sqrt(static_cast<double>(k));
    });
  const std::vector<double> shares = cuts.shares();
  ASSERT_EQ(shares.size(), 2u);
  std::printf("learned shares %.3f %.3f (equal times: 0.333 0.667)\n", shares[0], shares[1]);
  EXPECT_NEAR(shares[0] + shares[1], 1.0, 1e-12);
  // Half way from the even split at least; a busy host moves it, a broken update leaves it at 0.5.
  EXPECT_LT(shares[0], 0.42);
  EXPECT_GT(shares[0], 0.25);
}

}  // namespace
}  // namespace landslide
