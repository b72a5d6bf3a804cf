#include "core/nn/zero_rows.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace rlx::nn {
namespace {

constexpr std::int64_t kLanes = 16;
constexpr std::uint32_t kMagnitude = 0x7FFFFFFFu;  // every bit but the sign
constexpr std::uint32_t kExponent = 0x7F800000u;   // all ones: an infinity or a NaN

std::uint16_t valid_lanes(std::int64_t rows, std::int64_t c) {
  const std::int64_t left = rows - c * kLanes;
  return left >= kLanes ? static_cast<std::uint16_t>(0xFFFF)
                        : static_cast<std::uint16_t>((1u << left) - 1u);
}

#if !defined(__AVX512F__)
std::uint32_t bits_of(float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  return u;
}
#endif

}  // namespace

std::int64_t nonzero_rows(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                          std::uint16_t* mask) {
  const std::int64_t words = row_mask_words(rows);
  std::int64_t count = 0;
  for (std::int64_t c = 0; c < words; ++c) {
    const std::uint16_t valid = valid_lanes(rows, c);
    const float* p = x + c * kLanes;
#if defined(__AVX512F__)
    // OR of the bit patterns down the row; the row is nonzero where the magnitude bits are.
    __m512i acc = _mm512_setzero_si512();
    for (std::int64_t j = 0; j < cols; ++j, p += ld)
      acc = _mm512_or_si512(acc, _mm512_castps_si512(_mm512_maskz_loadu_ps(valid, p)));
    const auto m = static_cast<std::uint16_t>(
        _mm512_test_epi32_mask(acc, _mm512_set1_epi32(static_cast<int>(kMagnitude))));
#else
    std::uint32_t acc[kLanes] = {};
    for (std::int64_t j = 0; j < cols; ++j, p += ld)
      for (std::int64_t r = 0; r < kLanes; ++r)
        if ((valid >> r) & 1u) acc[r] |= bits_of(p[r]);
    std::uint16_t m = 0;
    for (std::int64_t r = 0; r < kLanes; ++r)
      if ((acc[r] & kMagnitude) != 0) m = static_cast<std::uint16_t>(m | (1u << r));
#endif
    mask[c] = m;
    count += std::popcount(m);
  }
  return count;
}

bool all_finite(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                const std::uint16_t* skipped_of) {
  const std::int64_t words = row_mask_words(rows);
  for (std::int64_t c = 0; c < words; ++c) {
    const std::uint16_t lanes =
        skipped_of == nullptr ? valid_lanes(rows, c)
                              : static_cast<std::uint16_t>(valid_lanes(rows, c) & ~skipped_of[c]);
    if (lanes == 0) continue;
    const float* p = x + c * kLanes;
#if defined(__AVX512F__)
    const __m512i exponent = _mm512_set1_epi32(static_cast<int>(kExponent));
    __mmask16 bad = 0;
    for (std::int64_t j = 0; j < cols; ++j, p += ld) {
      const __m512i v = _mm512_castps_si512(_mm512_maskz_loadu_ps(lanes, p));
      bad |= _mm512_mask_cmpeq_epi32_mask(lanes, _mm512_and_si512(v, exponent), exponent);
    }
    if (bad != 0) return false;
#else
    for (std::int64_t j = 0; j < cols; ++j, p += ld)
      for (std::int64_t r = 0; r < kLanes; ++r)
        if (((lanes >> r) & 1u) && (bits_of(p[r]) & kExponent) == kExponent) return false;
#endif
  }
  return true;
}

void pack_rows(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
               const std::uint16_t* mask, float* dst) {
  const std::int64_t words = row_mask_words(rows);
  for (std::int64_t j = 0; j < cols; ++j) {
    const float* col = x + j * ld;
#if defined(__AVX512F__)
    // The register form of compress: the memory form is microcoded on AMD's Zen 4.
    for (std::int64_t c = 0; c < words; ++c) {
      const __mmask16 m = mask[c];
      if (m == 0) continue;
      const __m512 v = _mm512_maskz_compress_ps(m, _mm512_maskz_loadu_ps(m, col + c * kLanes));
      const int n = std::popcount(mask[c]);
      _mm512_mask_storeu_ps(dst, static_cast<__mmask16>((1u << n) - 1u), v);
      dst += n;
    }
#else
    for (std::int64_t r = 0; r < rows; ++r)
      if ((mask[r / kLanes] >> (r % kLanes)) & 1u) *dst++ = col[r];
#endif
  }
}

void unpack_rows(const float* packed, std::int64_t rows, std::int64_t cols,
                 const std::uint16_t* mask, float* dst, std::int64_t ldd, bool add) {
  const std::int64_t words = row_mask_words(rows);
  for (std::int64_t j = 0; j < cols; ++j) {
    float* col = dst + j * ldd;
#if defined(__AVX512F__)
    for (std::int64_t c = 0; c < words; ++c) {
      const __mmask16 valid = valid_lanes(rows, c);
      const int n = std::popcount(mask[c]);
      const __m512 v = _mm512_maskz_expand_ps(
          mask[c], _mm512_maskz_loadu_ps(static_cast<__mmask16>((1u << n) - 1u), packed));
      packed += n;
      float* out = col + c * kLanes;
      _mm512_mask_storeu_ps(out, valid,
                            add ? _mm512_add_ps(_mm512_maskz_loadu_ps(valid, out), v) : v);
    }
#else
    for (std::int64_t r = 0; r < rows; ++r) {
      const float v = (mask[r / kLanes] >> (r % kLanes)) & 1u ? *packed++ : 0.0f;
      col[r] = add ? col[r] + v : v;
    }
#endif
  }
}

void keep_columns(float* m, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                  const std::uint16_t* mask) {
  std::int64_t to = 0;
  for (std::int64_t j = 0; j < cols; ++j) {
    if (((mask[j / kLanes] >> (j % kLanes)) & 1u) == 0) continue;
    if (to != j) std::copy_n(m + j * ld, rows, m + to * ld);  // to < j: no overlap
    ++to;
  }
}

}  // namespace rlx::nn
