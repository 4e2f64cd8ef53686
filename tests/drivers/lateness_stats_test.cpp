// The tick-lateness histogram against the exact order statistics of the same samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "swimbench/drivers/control_loops.hpp"

namespace swimbench::drivers {
namespace {

double exact_percentile(std::vector<std::uint32_t> v, double p) {
  const auto k = static_cast<std::size_t>(std::min<double>(
      static_cast<double>(v.size() - 1), std::floor(p / 100.0 * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

TEST(LatenessStats, PercentilesAreExactBelowAMillisecondAndWithinABinAbove) {
  std::mt19937 rng(3);
  // Mostly tens of microseconds, a tail of milliseconds, a few very late ticks.
  std::lognormal_distribution<double> late(4.0, 1.5);
  LatenessStats s;
  std::vector<std::uint32_t> all;
  for (int i = 0; i < 200000; ++i) {
    const auto v = static_cast<std::uint32_t>(std::min(late(rng), 4.0e9));
    s.record(v);
    all.push_back(v);
  }
  s.record(5000000000ull);  // past UINT32_MAX: capped
  all.push_back(UINT32_MAX);
  EXPECT_EQ(s.ticks(), all.size());
  EXPECT_EQ(s.max(), UINT32_MAX);
  for (double p : {0.0, 10.0, 50.0, 90.0, 99.0, 99.9, 99.99}) {
    const double want = exact_percentile(all, p), got = s.percentile(p);
    if (want < 1024)
      EXPECT_EQ(got, want) << "p" << p;
    else
      EXPECT_TRUE(got <= want && got >= want / (1 + 1.0 / 64))
          << "p" << p << ": " << got << " vs " << want;
  }
  EXPECT_EQ(s.percentile(100), UINT32_MAX);
}

TEST(LatenessStats, EmptyIsZeroAndOneTickIsItself) {
  LatenessStats s;
  EXPECT_EQ(s.percentile(99), 0.0);
  EXPECT_EQ(s.summary(), "0 ticks, p50 0 us, p99 0 us, max 0 us");
  s.record(123456);
  EXPECT_EQ(s.max(), 123456u);
  // One sample: its own bin's floor, never above it.
  EXPECT_LE(s.percentile(50), 123456.0);
  EXPECT_GE(s.percentile(50), 123456.0 / (1 + 1.0 / 64));
}

}  // namespace
}  // namespace swimbench::drivers
