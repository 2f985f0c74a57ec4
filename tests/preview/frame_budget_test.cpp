// A scene's frames judged by the resource policy before anything is drawn (frame_budget.hpp).
#include "dqanim/preview/frame_budget.hpp"

#include <gtest/gtest.h>

#include "dqanim/preview/scene_view.hpp"

namespace dqanim::preview {
namespace {

scene::Scene bodies(std::size_t count, int ghosts, bool trail) {
  scene::Scene s;
  s.bodies.resize(count);
  for (scene::BodySpec& b : s.bodies) {
    b.ghosts = ghosts;
    b.trail = trail;
  }
  return s;
}

TEST(FrameBudget, MeshDrawsAtAndJustOverTheLimit) {
  const policy::Policy p;
  // 1000 bodies × (1 + 999 ghosts) = 10^6 draws: exactly the default.
  EXPECT_EQ(meshDraws(bodies(1000, 999, false)), 1'000'000u);
  EXPECT_TRUE(checkFrameBudget(bodies(1000, 999, false), p).ok());
  scene::Scene over = bodies(1000, 999, false);
  over.bodies[0].ghosts = 1000;
  const Result<void> refused = checkFrameBudget(over, p);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(refused.error().message.rfind(
                "/bodies: 1000 bodies with their ghosts is 1000001 mesh draws in one frame, above "
                "the limit of 1000000 (draws_per_frame)",
                0),
            0u)
      << refused.error().message;
}

TEST(FrameBudget, AStrobeDrawsBodiesTimesPoses) {
  const policy::Policy p;
  EXPECT_EQ(meshDraws(bodies(10'000, 5, false), 100), 1'000'000u);  // ghosts are not drawn
  EXPECT_TRUE(checkFrameBudget(bodies(10'000, 0, false), p, 100).ok());
  const Result<void> refused = checkFrameBudget(bodies(10'000, 0, false), p, 1000);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "/bodies: 10000 bodies × 1000 poses is 10000000 mesh draws in one frame, above the "
            "limit of 1000000 (draws_per_frame); raise it with DQANIM_POLICY or "
            "DQANIM_LIMIT_DRAWS_PER_FRAME (docs/robustness.md, \"Resource policy\")");
}

TEST(FrameBudget, TrailPointsAtAndJustOverTheLimit) {
  policy::Policy p;
  const std::uint64_t per_trail = kTrailSamples + 2;
  EXPECT_EQ(trailPoints(bodies(10, 0, true)), 10 * per_trail);
  p.set(policy::Limit::kTrailPoints, 10 * per_trail);
  EXPECT_TRUE(checkFrameBudget(bodies(10, 0, true), p).ok());
  const Result<void> refused = checkFrameBudget(bodies(11, 0, true), p);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(
      refused.error().message.rfind("/bodies: the trails of 11 bodies is 6622 trail points", 0), 0u)
      << refused.error().message;
  // The default: 4,982 bodies with trails fit, 10,000 do not.
  EXPECT_TRUE(checkFrameBudget(bodies(4982, 0, true), policy::Policy{}).ok());
  EXPECT_FALSE(checkFrameBudget(bodies(10'000, 0, true), policy::Policy{}).ok());
}

TEST(FrameBudget, ImagePixelsOfTheFinalOutput) {
  scene::Scene s = bodies(1, 0, false);
  s.output.width = 16384;
  s.output.height = 4096;
  s.output.samples = 4;
  EXPECT_TRUE(checkFrameBudget(s, policy::Policy{}).ok());  // exactly 2^28
  s.output.height = 4097;
  const Result<void> refused = checkFrameBudget(s, policy::Policy{});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(
      refused.error().message.rfind("/output: 16384×4097 at 4 samples is 268500992 pixels", 0), 0u)
      << refused.error().message;
}

}  // namespace
}  // namespace dqanim::preview
