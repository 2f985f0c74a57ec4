// Both context backends: each gives GL ≥ 3.3 core where its library exists (skipped, with the
// reason, where it does not), and the backend names parse.
#include "gl_context.hpp"

#include <gtest/gtest.h>

namespace dqanim::renderer {
namespace {

void expectWorkingContext(GlContext& context, GlBackend backend) {
  EXPECT_EQ(context.backend(), backend);
  ASSERT_TRUE(context.makeCurrent().ok());
  const GladGLContext& gl = context.gl();
  GLint major = 0, minor = 0, profile = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33) << context.description();
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << context.description();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::printf("%s\n", context.description().c_str());
}

TEST(GlContext, OsmesaGivesCore33) {
  auto context = GlContext::create(GlBackend::kOsmesa);
  if (!context) GTEST_SKIP() << "OSMesa is not available here: " << context.error().message;
  expectWorkingContext(**context, GlBackend::kOsmesa);
}

TEST(GlContext, EglGivesCore33) {
  auto context = GlContext::create(GlBackend::kEgl);
  if (!context) GTEST_SKIP() << "EGL is not available here: " << context.error().message;
  expectWorkingContext(**context, GlBackend::kEgl);
}

TEST(GlContext, AutoPicksAWorkingBackend) {
  auto context = GlContext::create(GlBackend::kAuto);
  if (!context) {
    // Nothing works: the one message must say what was tried and what to install.
    EXPECT_NE(context.error().message.find("OSMesa"), std::string::npos);
    EXPECT_NE(context.error().message.find("EGL"), std::string::npos);
    EXPECT_NE(context.error().message.find("Install"), std::string::npos);
    GTEST_SKIP() << "no GL backend here: " << context.error().message;
  }
  EXPECT_NE((*context)->backend(), GlBackend::kAuto);
}

TEST(GlContext, BothBackendsLiveSideBySide) {
  auto osmesa = GlContext::create(GlBackend::kOsmesa);
  auto egl = GlContext::create(GlBackend::kEgl);
  if (!osmesa || !egl) GTEST_SKIP() << "needs both OSMesa and EGL";
  // Each context answers through its own function table after the other was made current.
  for (int round = 0; round < 2; ++round) {
    for (GlContext* c : {osmesa->get(), egl->get()}) {
      ASSERT_TRUE(c->makeCurrent().ok());
      GLint major = 0;
      c->gl().GetIntegerv(GL_MAJOR_VERSION, &major);
      EXPECT_GE(major, 3) << c->description();
    }
  }
}

TEST(GlBackendNames, ParseAndPrint) {
  for (GlBackend b : {GlBackend::kAuto, GlBackend::kOsmesa, GlBackend::kEgl}) {
    auto parsed = parseGlBackend(toString(b));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, b);
  }
  auto bad = parseGlBackend("vulkan");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            "unknown GL backend \"vulkan\": expected \"osmesa\", \"egl\" or \"auto\"");
}

}  // namespace
}  // namespace dqanim::renderer
