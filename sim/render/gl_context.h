#pragma once
/// @file
/// An off-screen OpenGL context on OSMesa: no X server, no GPU.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vantage::sim {

/// Owns an OSMesa RGBA context and its colour buffer. Construct it, call MakeCurrent(), draw
/// with OpenGL, then read the pixels. Move-only; the context is destroyed with the object.
class GlContext {
 public:
  /// @throws std::runtime_error when OSMesa cannot create a context of that size.
  GlContext(int width_px, int height_px);
  ~GlContext();
  GlContext(GlContext&&) noexcept;
  GlContext& operator=(GlContext&&) noexcept;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Binds the context and its buffer to the calling thread.
  /// @throws std::runtime_error when OSMesa refuses.
  void MakeCurrent();

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  /// The colour buffer, RGBA8, bottom row first (OpenGL's order).
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }

  /// GL_RENDERER of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string Renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_px_ = 0;
  int height_px_ = 0;
  std::vector<std::uint8_t> rgba_;
};

/// Creates a 1×1 context and returns its GL_RENDERER and GL_VERSION, e.g. "llvmpipe (...)".
std::string ProbeGlRenderer();

}  // namespace vantage::sim
