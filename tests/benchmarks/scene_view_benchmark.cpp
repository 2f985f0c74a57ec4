// The scene view of a long parent chain: building the view (bounds and trails) and one frame with
// ghosts, against the per-body evaluation it replaced (worldMotion(i).poseAt() walks body i's whole
// chain, so a chain of n bodies cost n²/2 pose products per sample time), run side by side.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "dqanim/kinematics/motions.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace {

using namespace dqanim;

/// A chain of `n` helical bodies, each the parent of the next, every one with a trail and 8 ghosts.
scene::Scene chainScene(int n) {
  std::string text = R"({"time": {"start": 0, "end": 2}, "bodies": [)";
  for (int i = 0; i < n; ++i) {
    text += i ? "," : "";
    text += R"({"name": "b)" + std::to_string(i) + R"(", "mesh": {"primitive": "cube"},)";
    if (i > 0) text += R"("parent": "b)" + std::to_string(i - 1) + R"(",)";
    text +=
        R"("trail": true, "ghosts": 8, "motion": {"type": "helix", "alpha": 0.01, "beta": 0.002}})";
  }
  text += "]}";
  return scene::parseScene(text, "chain.json", ".").value().scene;
}

struct Chain {
  scene::Scene scene;
  scene::SceneMotion motion;
  std::vector<renderer::MeshHandle> handles;
  std::vector<renderer::Bounds> bounds;
};

Chain chain(int n) {
  scene::Scene s = chainScene(n);
  scene::SceneMotion m = scene::SceneMotion::build(s).value();
  std::vector<renderer::MeshHandle> handles;
  for (int i = 0; i < n; ++i) handles.push_back({static_cast<std::uint32_t>(i + 1)});
  return {std::move(s), std::move(m), std::move(handles),
          std::vector<renderer::Bounds>(static_cast<std::size_t>(n),
                                        renderer::Bounds{glm::vec3(-0.5f), glm::vec3(0.5f)})};
}

/// The view as it is built: bounds, trails (worldPoses() per time) and camera.
void BM_SceneViewChain(benchmark::State& state) {
  const Chain c = chain(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const preview::SceneView view(c.scene, c.motion, c.handles, c.bounds, 4.0 / 3.0);
    benchmark::DoNotOptimize(view.motionBounds());
  }
}
BENCHMARK(BM_SceneViewChain)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

/// The baseline: the trails alone, evaluated per body as before (worldMotion(i).poseAt()).
void BM_TrailsPerBodyBaseline(benchmark::State& state) {
  const Chain c = chain(static_cast<int>(state.range(0)));
  const std::vector<double> times = sampleTimes(0.0, 2.0, preview::kTrailSamples);
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < c.scene.bodies.size(); ++i) {
      for (double t : times) sum += c.motion.worldMotion(i).poseAt(t).translation().x();
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_TrailsPerBodyBaseline)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

/// One frame with 8 ghosts per body.
void BM_SceneViewChainFrame(benchmark::State& state) {
  const Chain c = chain(static_cast<int>(state.range(0)));
  const preview::SceneView view(c.scene, c.motion, c.handles, c.bounds, 4.0 / 3.0);
  for (auto _ : state) benchmark::DoNotOptimize(view.frameAt(1.5));
}
BENCHMARK(BM_SceneViewChainFrame)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
