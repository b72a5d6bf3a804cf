#include "core/nn/zero_rows.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>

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

#if defined(__AVX512F__)
namespace {

// The words of one column group: G registers of 16 rows, columns outer so that the matrix is
// read in memory order (rows 16 c0 to 16 (c0 + G) of column j, then of column j + 1).
template <int G>
void nonzero_group(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                   std::int64_t c0, std::uint16_t* mask) {
  __m512i acc[G];
  __mmask16 valid[G];
#pragma GCC unroll 16
  for (int g = 0; g < G; ++g) {
    acc[g] = _mm512_setzero_si512();
    valid[g] = c0 + g < row_mask_words(rows) ? valid_lanes(rows, c0 + g) : 0;
  }
  const float* p = x + c0 * kLanes;
  for (std::int64_t j = 0; j < cols; ++j, p += ld)
#pragma GCC unroll 16
    for (int g = 0; g < G; ++g)  // OR of the bit patterns down each row
      acc[g] = _mm512_or_si512(
          acc[g], _mm512_castps_si512(_mm512_maskz_loadu_ps(valid[g], p + g * kLanes)));
  const __m512i magnitude = _mm512_set1_epi32(static_cast<int>(kMagnitude));
#pragma GCC unroll 16
  for (int g = 0; g < G; ++g)
    if (valid[g] != 0)
      mask[c0 + g] = static_cast<std::uint16_t>(_mm512_test_epi32_mask(acc[g], magnitude));
}

template <int G>
bool finite_group(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                  std::int64_t c0, const std::uint16_t* skipped_of) {
  __mmask16 lanes[G];
  __m512i acc[G];  // the largest exponent field down each row: all ones for an inf or a NaN
#pragma GCC unroll 16
  for (int g = 0; g < G; ++g) {
    const std::int64_t c = c0 + g;
    lanes[g] = c >= row_mask_words(rows) ? 0
               : skipped_of == nullptr
                   ? valid_lanes(rows, c)
                   : static_cast<__mmask16>(valid_lanes(rows, c) & ~skipped_of[c]);
    acc[g] = _mm512_setzero_si512();
  }
  const __m512i exponent = _mm512_set1_epi32(static_cast<int>(kExponent));
  const float* p = x + c0 * kLanes;
  for (std::int64_t j = 0; j < cols; ++j, p += ld)
#pragma GCC unroll 16
    for (int g = 0; g < G; ++g)
      acc[g] = _mm512_max_epu32(
          acc[g],
          _mm512_and_si512(_mm512_castps_si512(_mm512_maskz_loadu_ps(lanes[g], p + g * kLanes)),
                           exponent));
  __mmask16 bad = 0;
#pragma GCC unroll 16
  for (int g = 0; g < G; ++g) bad |= _mm512_cmpeq_epi32_mask(acc[g], exponent);
  return bad == 0;
}

// Groups of up to 16 words (256 rows); G is the smallest power of two that covers a group.
template <typename F>
bool by_groups(std::int64_t rows, F&& f) {
  const std::int64_t words = row_mask_words(rows);
  for (std::int64_t c0 = 0; c0 < words; c0 += 16) {
    const std::int64_t left = words - c0;
    const bool ok = left > 8   ? f(std::integral_constant<int, 16>{}, c0)
                    : left > 4 ? f(std::integral_constant<int, 8>{}, c0)
                    : left > 2 ? f(std::integral_constant<int, 4>{}, c0)
                    : left > 1 ? f(std::integral_constant<int, 2>{}, c0)
                               : f(std::integral_constant<int, 1>{}, c0);
    if (!ok) return false;
  }
  return true;
}

}  // namespace
#endif

std::int64_t nonzero_rows(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                          std::uint16_t* mask) {
  const std::int64_t words = row_mask_words(rows);
#if defined(__AVX512F__)
  by_groups(rows, [&](auto g, std::int64_t c0) {
    nonzero_group<decltype(g)::value>(x, rows, cols, ld, c0, mask);
    return true;
  });
#else
  for (std::int64_t c = 0; c < words; ++c) {
    const std::uint16_t valid = valid_lanes(rows, c);
    const float* p = x + c * kLanes;
    std::uint32_t acc[kLanes] = {};
    for (std::int64_t j = 0; j < cols; ++j, p += ld)
      for (std::int64_t r = 0; r < kLanes; ++r)
        if ((valid >> r) & 1u) acc[r] |= bits_of(p[r]);
    std::uint16_t m = 0;
    for (std::int64_t r = 0; r < kLanes; ++r)
      if ((acc[r] & kMagnitude) != 0) m = static_cast<std::uint16_t>(m | (1u << r));
    mask[c] = m;
  }
#endif
  std::int64_t count = 0;
  for (std::int64_t c = 0; c < words; ++c) count += std::popcount(mask[c]);
  return count;
}

bool all_finite(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                const std::uint16_t* skipped_of) {
#if defined(__AVX512F__)
  return by_groups(rows, [&](auto g, std::int64_t c0) {
    return finite_group<decltype(g)::value>(x, rows, cols, ld, c0, skipped_of);
  });
#else
  const std::int64_t words = row_mask_words(rows);
  for (std::int64_t c = 0; c < words; ++c) {
    const std::uint16_t lanes =
        skipped_of == nullptr ? valid_lanes(rows, c)
                              : static_cast<std::uint16_t>(valid_lanes(rows, c) & ~skipped_of[c]);
    const float* p = x + c * kLanes;
    for (std::int64_t j = 0; j < cols; ++j, p += ld)
      for (std::int64_t r = 0; r < kLanes; ++r)
        if (((lanes >> r) & 1u) && (bits_of(p[r]) & kExponent) == kExponent) return false;
  }
  return true;
#endif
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
      const int n = std::popcount(mask[c]);
      const __m512 v = _mm512_maskz_compress_ps(m, _mm512_maskz_loadu_ps(m, col + c * kLanes));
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
