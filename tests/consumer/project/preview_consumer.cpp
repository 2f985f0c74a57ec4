#include <dqanim/preview/scene_renderer.hpp>
#include <cstdio>
#include <string>
int main(int argc, char** argv) {
  if (argc != 4) return 2;
  auto renderer = dqanim::preview::SceneRenderer::open(argv[1]);
  if (!renderer) { std::fprintf(stderr, "%s\n", renderer.error().message.c_str()); return 2; }
  auto image = renderer->frame(std::stoi(argv[2]));
  if (!image || image->width <= 0) return 1;
  auto written = renderer->writeFrame(std::stoi(argv[2]), argv[3]);
  return written ? 0 : 1;
}
