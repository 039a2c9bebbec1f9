#include "sim/render/gl_context.h"

#include <GL/gl.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace vantage::sim {
namespace {

TEST(GlContext, ClearsToTheRequestedColourHeadless) {
  GlContext context(8, 4);
  context.MakeCurrent();
  glClearColor(1.0F, 0.0F, 0.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  ASSERT_EQ(context.rgba().size(), 8U * 4U * 4U);
  for (std::size_t i = 0; i < context.rgba().size(); i += 4) {
    EXPECT_EQ(context.rgba()[i + 0], 255);
    EXPECT_EQ(context.rgba()[i + 1], 0);
    EXPECT_EQ(context.rgba()[i + 2], 0);
    EXPECT_EQ(context.rgba()[i + 3], 255);
  }
  EXPECT_FALSE(context.Renderer().empty());
}

TEST(GlContext, RejectsAnEmptySize) { EXPECT_THROW(GlContext(0, 10), std::runtime_error); }

TEST(GlContext, ProbeNamesTheRenderer) {
  const std::string renderer = ProbeGlRenderer();
  EXPECT_NE(renderer.find("OpenGL"), std::string::npos) << renderer;
}

}  // namespace
}  // namespace vantage::sim
