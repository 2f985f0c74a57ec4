// Renders testing::everythingFrame() at 96×72 with 4 samples and writes the raw RGB bytes to the
// file named by argv[1]. The GL tests run it as a child process with different LP_NUM_THREADS.
#include <cstdio>
#include <fstream>

#include "renderer/renderer.hpp"
#include "test_scenes.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: renderer_probe OUTPUT.rgb\n");
    return 2;
  }
  auto renderer = dqanim::Renderer::create(96, 72, 4);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().message.c_str());
    return 1;
  }
  auto cube = renderer->addMesh(dqanim::makeCube(2.0f));
  if (!cube) return 1;
  auto image = renderer->render(dqanim::testing::everythingFrame(*cube));
  if (!image) {
    std::fprintf(stderr, "%s\n", image.error().message.c_str());
    return 1;
  }
  std::ofstream(argv[1], std::ios::binary)
      .write(reinterpret_cast<const char*>(image->pixels.data()),
             static_cast<std::streamsize>(image->pixels.size()));
  return 0;
}
