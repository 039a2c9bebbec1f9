#pragma once
/// @file
/// An RGB8 image and its PNG encoding (libpng). The encoding is deterministic: the same pixels
/// give the same bytes (no time stamp, fixed compression settings).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vantage::sim {

/// RGB8, top row first (the way PNG and people read it).
struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  ///< width_px · height_px · 3 bytes

  /// The pixel at column x (from the left) and row y (from the top).
  std::array<std::uint8_t, 3> At(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width_px + x) * 3U;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// The PNG file's bytes. @throws std::invalid_argument if the image is empty or mis-sized.
std::string EncodePng(const Image& image);

/// Decodes an RGB8 or RGBA8 PNG (alpha dropped), for tests and tools.
/// @throws std::runtime_error naming the file if it is not such a PNG.
Image ReadPng(const std::filesystem::path& path);

/// Writes EncodePng(image) to `path` atomically (temp file + rename).
/// @throws std::runtime_error naming the path when it cannot be written.
void WritePng(const std::filesystem::path& path, const Image& image);

}  // namespace vantage::sim
