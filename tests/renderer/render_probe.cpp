// Renders test::everythingFrame() at 160×120 with 4 samples (argv[2]: "supersample", the
// default, or "multisample") and writes the raw RGB bytes to the file named by argv[1]. The GL
// tests run it as a child process with different LP_NUM_THREADS. 160×120 is above the height from
// which the supersamples are averaged on two threads.
#include <cstdio>
#include <fstream>
#include <string>

#include "dqanim/renderer/renderer.hpp"
#include "test_scenes.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: renderer_probe OUTPUT.rgb [supersample|multisample]\n");
    return 2;
  }
  const bool multisample = argc == 3 && std::string(argv[2]) == "multisample";
  auto renderer = dqanim::renderer::Renderer::create(
      160, 120, 4, dqanim::renderer::GlBackend::kAuto,
      multisample ? dqanim::renderer::Antialiasing::kMultisample
                  : dqanim::renderer::Antialiasing::kSupersample);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().message.c_str());
    return 1;
  }
  auto cube = renderer->addMesh(dqanim::renderer::makeCube(2.0f));
  if (!cube) return 1;
  auto image = renderer->render(dqanim::test::everythingFrame(*cube));
  if (!image) {
    std::fprintf(stderr, "%s\n", image.error().message.c_str());
    return 1;
  }
  std::ofstream(argv[1], std::ios::binary)
      .write(reinterpret_cast<const char*>(image->pixels.data()),
             static_cast<std::streamsize>(image->pixels.size()));
  return 0;
}
