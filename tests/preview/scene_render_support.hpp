#pragma once
// Rendering a scene's frames in a GL test of the preview layer: parse, build the motion and the
// GL side, draw the frames at chosen times with the scene view. A test that renders skips first
// where no GL context can be made at all (DQANIM_SKIP_WITHOUT_GL, support/gl_probe.hpp); past
// that, every failure to build or draw fails it with the reason.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "dqanim/preview/scene_gl.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {

/// The scene of `text` (relative paths from the current directory); the test fails when it does
/// not parse.
inline scene::Scene parseSceneText(const std::string& text) {
  auto loaded = scene::parseScene(text, "t.json", ".");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded->scene) : scene::Scene{};
}

/// The frames of `s` at `times` (SceneView::frameAt()) at the scene's output size and samples;
/// nothing, and the test has failed with the reason, where the motion, the meshes or the renderer
/// cannot be made.
inline std::optional<std::vector<image::Image>> renderFrames(const scene::Scene& s,
                                                             const std::vector<double>& times) {
  auto motion = scene::SceneMotion::build(s);
  if (!motion) {
    ADD_FAILURE() << "SceneMotion::build: " << motion.error().message;
    return std::nullopt;
  }
  auto gl = createSceneGl(s);
  if (!gl) {
    ADD_FAILURE() << "createSceneGl: " << gl.error().message;
    return std::nullopt;
  }
  const SceneView view(s, *motion, gl->meshes.handles, gl->meshes.bounds,
                       static_cast<double>(s.output.width) / s.output.height);
  std::vector<image::Image> frames;
  for (const double t : times) {
    auto image = gl->renderer.render(view.frameAt(t));
    if (!image) {
      ADD_FAILURE() << "Renderer::render at t = " << t << ": " << image.error().message;
      return std::nullopt;
    }
    frames.push_back(std::move(*image));
  }
  return frames;
}

}  // namespace dqanim::preview
