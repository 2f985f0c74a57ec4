// Soak of the front door (built, not run by ctest; the suite runs a short version in
// tests/preview/scene_renderer_test.cpp): one warm SceneRenderer draws FRAMES frames of a scene in
// one process; resident memory (VmRSS) is sampled after a warm-up and at every tenth of the run.
// Peers fail here: Open3D's offscreen renderer grows until it returns blank images after ~10^5
// renders (isl-org/Open3D #6791, #6912).
//
//   build/default/tests/benchmarks/scene_renderer_soak [FRAMES [WxH [SCENE]]]
//       FRAMES default 100000, WxH default 320x240, SCENE default scenes/parent_child.json
//
// Exit 0 when the resident memory at the end is within 5 % of the warm one and no frame was blank
// (every pixel the colour of the first), 1 otherwise, 2 for bad arguments or a scene that fails.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "dqanim/preview/scene_renderer.hpp"
#include "support/frame_checks.hpp"

int main(int argc, char** argv) {
  using namespace dqanim;
  const long frames = argc > 1 ? std::stol(argv[1]) : 100000;
  int width = 320, height = 240;
  if (argc > 2 && std::sscanf(argv[2], "%dx%d", &width, &height) != 2) return 2;
  const std::filesystem::path scene =
      argc > 3 ? std::filesystem::path(argv[3])
               : std::filesystem::path(DQANIM_SOURCE_DIR) / "scenes/parent_child.json";
  preview::SceneRendererOptions options;
  options.width = width;
  options.height = height;
  auto renderer = preview::SceneRenderer::open(scene, options);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().message.c_str());
    return 2;
  }
  const long warm_up = std::min(frames / 10, 2000L);
  long warm = 0, peak = 0, blanks = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < frames; ++i) {
    auto image = renderer->frame(static_cast<int>(i % renderer->frameCount()));
    if (!image) {
      std::fprintf(stderr, "frame %ld: %s\n", i, image.error().message.c_str());
      return 1;
    }
    if (test::isBlank(*image)) ++blanks;
    if (i + 1 == warm_up) warm = test::residentKiB();
    if ((i + 1) % std::max(frames / 10, 1L) == 0) {
      const long rss = test::residentKiB();
      if (i + 1 > warm_up) peak = std::max(peak, rss);
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%8ld frames  %7.1f s  %6.2f ms/frame  RSS %ld KiB\n", i + 1, s,
                  1e3 * s / (i + 1), rss);
      std::fflush(stdout);
    }
  }
  const long end = test::residentKiB();
  const double growth = warm > 0 ? 100.0 * (end - warm) / warm : 0.0;
  std::printf("warm RSS %ld KiB, peak %ld KiB, end %ld KiB (%+.2f %%), blank frames %ld of %ld\n",
              warm, std::max(peak, end), end, growth, blanks, frames);
  return blanks == 0 && growth <= 5.0 ? 0 : 1;
}
