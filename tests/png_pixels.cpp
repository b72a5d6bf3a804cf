#include "tests/png_pixels.hpp"

#include <zlib.h>

#include <cstdlib>
#include <stdexcept>
#include <unordered_set>

namespace rlx::test {
namespace {

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) |
         (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}

// The Paeth predictor of PNG filter type 4 (PNG spec, section 9.4).
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

RgbaImage decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
    throw std::runtime_error("not a PNG");
  RgbaImage img;
  int colour_type = -1;
  std::string idat;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t len = be32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (at + 12 + len > bytes.size()) throw std::runtime_error("truncated PNG chunk " + type);
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      img.width = static_cast<int>(be32(bytes, data));
      img.height = static_cast<int>(be32(bytes, data + 4));
      colour_type = std::uint8_t(bytes[data + 9]);
      if (bytes[data + 8] != 8 || (colour_type != 2 && colour_type != 6) || bytes[data + 12] != 0)
        throw std::runtime_error("PNG: only 8-bit RGB/RGBA, not interlaced");
    } else if (type == "IDAT") {
      idat += bytes.substr(data, len);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + len;
  }
  if (colour_type < 0 || img.width <= 0 || img.height <= 0)
    throw std::runtime_error("PNG: no IHDR");
  const int channels = colour_type == 6 ? 4 : 3;
  const std::size_t stride = static_cast<std::size_t>(img.width) * channels;
  std::string raw((stride + 1) * static_cast<std::size_t>(img.height), '\0');
  uLongf raw_len = raw.size();
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &raw_len,
                 reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      raw_len != raw.size())
    throw std::runtime_error("PNG: corrupt image data");
  std::vector<std::uint8_t> prev(stride, 0), cur(stride);
  img.pixels.reserve(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * (stride + 1);
    const int filter = std::uint8_t(raw[row]);
    for (std::size_t i = 0; i < stride; ++i) {
      const int x = std::uint8_t(raw[row + 1 + i]);
      const int a = i >= std::size_t(channels) ? cur[i - channels] : 0;
      const int b = prev[i];
      const int c = i >= std::size_t(channels) ? prev[i - channels] : 0;
      int v = 0;
      switch (filter) {
        case 0:
          v = x;
          break;
        case 1:
          v = x + a;
          break;
        case 2:
          v = x + b;
          break;
        case 3:
          v = x + (a + b) / 2;
          break;
        case 4:
          v = x + paeth(a, b, c);
          break;
        default:
          throw std::runtime_error("PNG: bad filter type");
      }
      cur[i] = static_cast<std::uint8_t>(v & 0xff);
    }
    for (int px = 0; px < img.width; ++px) {
      const std::uint8_t* p = &cur[static_cast<std::size_t>(px) * channels];
      img.pixels.push_back((std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
                           (std::uint32_t(p[2]) << 8) | (channels == 4 ? p[3] : 0xffu));
    }
    prev.swap(cur);
  }
  return img;
}

std::size_t distinct_colours(const RgbaImage& image) {
  return std::unordered_set<std::uint32_t>(image.pixels.begin(), image.pixels.end()).size();
}

std::size_t count_colour(const RgbaImage& image, std::uint32_t rgb) {
  std::size_t n = 0;
  for (std::uint32_t p : image.pixels) n += (p >> 8) == rgb;
  return n;
}

}  // namespace rlx::test
