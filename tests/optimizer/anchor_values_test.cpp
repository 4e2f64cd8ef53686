// The anchor values of conventions.md (computed independently twice, N >= 1000), within 0.5 %.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

TEST(AnchorValues, ThreeLinkLowReCircle) {
  const SwimmerModel model(three_link_modes(), low_re(), 1000);
  const auto e = evaluate(model, Gait(circle_gait(1.0)));
  EXPECT_NEAR(std::hypot(e.displacement.x(), e.displacement.y()), 0.0513, 0.005 * 0.0513);
}

TEST(AnchorValues, SerpenoidLowReAmplitude6p5) {
  const SwimmerModel model(serpenoid_modes(), low_re(), 1000);
  const auto e = evaluate(model, Gait(circle_gait(6.5)));
  EXPECT_NEAR(std::abs(e.displacement.x()), 0.1747, 0.005 * 0.1747);
  EXPECT_NEAR(e.cost, 0.690, 0.005 * 0.690);
  EXPECT_NEAR(e.efficiency, 0.253, 0.005 * 0.253);
}

TEST(AnchorValues, SerpenoidLowReAmplitude4) {
  const SwimmerModel model(serpenoid_modes(), low_re(), 1000);
  const auto e = evaluate(model, Gait(circle_gait(4.0)));
  EXPECT_NEAR(std::abs(e.displacement.x()), 0.1032, 0.005 * 0.1032);
  EXPECT_NEAR(e.cost, 0.478, 0.005 * 0.478);
  EXPECT_NEAR(e.efficiency, 0.216, 0.005 * 0.216);
}

// The shipped example files carry the same anchors and go through the file reader.
TEST(AnchorValues, ExampleFilesMatchTheirAnchors) {
  for (const char* name : {"serpenoid_low_re_a6.5", "serpenoid_low_re_a4"}) {
    const auto file = read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/" + name + ".json");
    const SwimmerModel model(file.modes, file.fluid, 1000);
    const auto e = evaluate(model, file.make_gait());
    const double expected = std::string(name).ends_with("6.5") ? 0.253 : 0.216;
    EXPECT_NEAR(e.efficiency, expected, 0.005 * expected) << name;
  }
}

}  // namespace
}  // namespace swimbench::optimizer
