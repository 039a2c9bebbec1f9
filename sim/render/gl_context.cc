#include "sim/render/gl_context.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>

namespace vantage::sim {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
};

GlContext::GlContext(int width_px, int height_px)
    : impl_(std::make_unique<Impl>()), width_px_(width_px), height_px_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    throw std::runtime_error("render size must be within 1..8192 px, got " +
                             std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesaCreateContextAttribs failed");
  }
  rgba_.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4U, 0);
}

GlContext::~GlContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

GlContext::GlContext(GlContext&&) noexcept = default;
GlContext& GlContext::operator=(GlContext&&) noexcept = default;

void GlContext::MakeCurrent() {
  if (OSMesaMakeCurrent(impl_->context, rgba_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_) ==
      0) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

std::string GlContext::Renderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer != nullptr ? renderer : "(unknown)";
}

std::string ProbeGlRenderer() {
  GlContext context(1, 1);
  context.MakeCurrent();
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return context.Renderer() + ", OpenGL " + (version != nullptr ? version : "(unknown)");
}

}  // namespace vantage::sim
