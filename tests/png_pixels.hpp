#pragma once
// A minimal PNG reader for tests (8-bit RGB / RGBA, not interlaced: what Chromium's
// screenshots and PLplot's cairo driver write), so a test can look at the pixels of an image.
#include <cstdint>
#include <string>
#include <vector>

namespace rlx::test {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  // 0xRRGGBBAA, row-major
};

// Throws std::runtime_error for anything it does not read (another colour type, a bad CRC is
// not checked, a truncated or corrupt stream is).
RgbaImage decode_png(const std::string& bytes);

// Number of distinct colours in the image.
std::size_t distinct_colours(const RgbaImage& image);

// Pixels whose red, green and blue are exactly `rgb` (0xRRGGBB), whatever their alpha.
std::size_t count_colour(const RgbaImage& image, std::uint32_t rgb);

}  // namespace rlx::test
