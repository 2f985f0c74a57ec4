// Uses the installed scene, preview, renderer and image libraries: loads a scene file, renders
// its first frame at 160×120 and writes it as a PNG.
//
//   preview_consumer SCENE.json OUT.png
//
// Exit 0 written, 1 a failure, 2 bad arguments or scene, 77 no GL context (the test is skipped).
#include <cstdio>
#include <dqanim/image/png.hpp>
#include <dqanim/preview/scene_meshes.hpp>
#include <dqanim/preview/scene_view.hpp>
#include <dqanim/renderer/renderer.hpp>
#include <dqanim/scene/scene_motion.hpp>
#include <dqanim/scene/scene_parser.hpp>

int main(int argc, char** argv) {
  using namespace dqanim;
  if (argc != 3) {
    std::fprintf(stderr, "usage: preview_consumer SCENE.json OUT.png\n");
    return 2;
  }
  auto loaded = scene::loadSceneFile(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 2;
  }
  scene::Scene& s = loaded->scene;
  s.output.width = 160;
  s.output.height = 120;
  auto motion = scene::SceneMotion::build(s);
  if (!motion) {
    std::fprintf(stderr, "%s\n", motion.error().message.c_str());
    return 2;
  }
  auto renderer = renderer::Renderer::create(s.output.width, s.output.height, s.output.samples);
  if (!renderer) {
    std::fprintf(stderr, "no GL context, skipped: %s\n", renderer.error().message.c_str());
    return 77;
  }
  auto meshes = preview::uploadBodyMeshes(*renderer, s);
  if (!meshes) {
    std::fprintf(stderr, "%s\n", meshes.error().message.c_str());
    return 1;
  }
  const preview::SceneView view(s, *motion, meshes->handles, meshes->bounds,
                                static_cast<double>(s.output.width) / s.output.height);
  auto image = renderer->render(view.frameAt(s.time.start));
  if (!image) {
    std::fprintf(stderr, "%s\n", image.error().message.c_str());
    return 1;
  }
  if (auto written = image::writePng(argv[2], *image); !written) {
    std::fprintf(stderr, "%s\n", written.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s (%dx%d, %s)\n", argv[2], s.output.width, s.output.height,
              renderer->glDescription().c_str());
  return 0;
}
