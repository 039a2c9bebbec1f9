#include "sim/render/image.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "common/atomic_file.h"

namespace vantage::sim {

namespace {

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void NoFlush(png_structp /*png*/) {}

[[noreturn]] void PngError(png_structp /*png*/, png_const_charp message) {
  throw std::runtime_error(std::string("libpng: ") + message);
}

void PngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

}  // namespace

std::string EncodePng(const Image& image) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width_px) * image.height_px * 3U) {
    throw std::invalid_argument("EncodePng: image is empty or its buffer does not match its size");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, &PngError, &PngWarning);
  if (png == nullptr) throw std::runtime_error("png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* png;
    png_infop* info;
    ~Guard() { png_destroy_write_struct(png, info); }
  } guard{&png, &info};
  if (info == nullptr) throw std::runtime_error("png_create_info_struct failed");

  std::string out;
  png_set_write_fn(png, &out, &AppendToString, &NoFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width_px),
               static_cast<png_uint_32>(image.height_px), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  for (int y = 0; y < image.height_px; ++y) {
    // libpng takes a non-const row pointer but only reads it.
    auto* row =
        const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) * image.width_px * 3U);
    png_write_row(png, row);
  }
  png_write_end(png, nullptr);
  return out;
}

Image ReadPng(const std::filesystem::path& path) {
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&decoded, path.c_str()) == 0) {
    throw std::runtime_error(path.string() + ": not a readable PNG (" + decoded.message + ")");
  }
  decoded.format = PNG_FORMAT_RGB;
  Image image;
  image.width_px = static_cast<int>(decoded.width);
  image.height_px = static_cast<int>(decoded.height);
  image.rgb.resize(PNG_IMAGE_SIZE(decoded));
  if (png_image_finish_read(&decoded, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string message = decoded.message;
    png_image_free(&decoded);
    throw std::runtime_error(path.string() + ": PNG decode failed (" + message + ")");
  }
  return image;
}

void WritePng(const std::filesystem::path& path, const Image& image) {
  common::WriteFileAtomically(path, EncodePng(image));
}

}  // namespace vantage::sim
