#pragma once
// Image: an 8-bit RGBA picture in memory, and its PNG file form (libpng).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace graspsim::render {

/// An RGBA image, 8 bits per channel, rows stored top row first (row y = 0 is the top of the
/// picture), pixels left to right: pixel (x, y) is rgba[4 * (y * width + x) + c], c = R, G, B, A.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  /// The four channels of pixel (x, y); x in [0, width), y in [0, height) from the top.
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * width + x);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
  bool operator==(const Image& o) const { return width == o.width && height == o.height && rgba == o.rgba; }
};

struct PngOptions {
  /// zlib level 0-9. 1 is the default: for frame sequences PNG writing costs more than
  /// rendering, and level 1 is several times faster than 6 for ~1.5x the size.
  int compression_level = 1;
  /// Keep the alpha channel (false: write RGB, which is smaller and faster; the renderer's
  /// alpha is always 255).
  bool keep_alpha = false;
};

/// Writes the image as a PNG file. Throws graspsim::Error naming the path if the file cannot
/// be opened or written, or if the image is empty or inconsistent.
void writePng(const Image& image, const std::string& path, const PngOptions& options = {});

/// Reads a PNG (any bit depth / colour type libpng can expand to 8-bit RGBA). Throws
/// graspsim::Error naming the path on failure. Used by tests and tools to check output.
Image readPng(const std::string& path);

}  // namespace graspsim::render
