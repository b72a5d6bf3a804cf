// GCC 12 false positive inside its own AVX-512 intrinsics (GCC bug 105593).
#pragma GCC diagnostic ignored "-Wuninitialized"
#include "core/nn/gemm.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace rlx::nn {
namespace {

#if defined(__AVX512F__)

constexpr int kLanes = 16;
constexpr int kTileRows = 2 * kLanes;  // two registers of rows
constexpr int kTileCols = 8;           // 2 x 8 accumulators + 2 loads + 1 broadcast of 32

__mmask16 lanes(std::int64_t count) {
  return count >= kLanes ? static_cast<__mmask16>(0xFFFF)
                         : static_cast<__mmask16>((1u << count) - 1u);
}

template <GemmOut O>
__m512 finish(__m512 s, __mmask16 mask, const float* c, const float* bias, const float* gate) {
  if constexpr (O == GemmOut::kStore) {
    return _mm512_add_ps(_mm512_setzero_ps(), s);  // 0 + s, as Eigen's C = 0; C += s (+0 for -0)
  } else if constexpr (O == GemmOut::kStoreReluGate) {
    const __m512 v = _mm512_add_ps(_mm512_setzero_ps(), s);
    const __mmask16 on =
        _mm512_cmp_ps_mask(_mm512_maskz_loadu_ps(mask, gate), _mm512_setzero_ps(), _CMP_GT_OQ);
    return _mm512_maskz_mov_ps(on, v);
  } else if constexpr (O == GemmOut::kAdd) {
    return _mm512_add_ps(_mm512_maskz_loadu_ps(mask, c), s);
  } else {
    const __m512 v = _mm512_add_ps(s, _mm512_maskz_loadu_ps(mask, bias));
    if constexpr (O == GemmOut::kBiasRelu) return _mm512_max_ps(_mm512_setzero_ps(), v);
    return v;
  }
}

// One tile: R registers of rows from i0 (the last one masked by `last`), NR columns from j0.
// The loops over r and c are unrolled at compile time so that the R x NR accumulators stay
// in registers (GCC keeps an array that a loop indexes in memory otherwise).
template <int R, int NR, GemmOut O>
void tile(const GemmArgs& g, std::int64_t i0, std::int64_t j0, __mmask16 last) {
  const std::int64_t k = g.k, lda = g.lda, bsp = g.bsp, bsj = g.bsj;
  constexpr auto kAll = static_cast<__mmask16>(0xFFFF);
  __m512 acc[R][NR];
#pragma GCC unroll 4
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 8
    for (int c = 0; c < NR; ++c) acc[r][c] = _mm512_setzero_ps();
  const float* a = g.a + i0;
  const float* b = g.b + j0 * bsj;
  for (std::int64_t p = 0; p < k; ++p, a += lda, b += bsp) {
    __m512 av[R];
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r)
      av[r] = _mm512_maskz_loadu_ps(r + 1 == R ? last : kAll, a + r * kLanes);
#pragma GCC unroll 8
    for (int c = 0; c < NR; ++c) {
      const __m512 bv = _mm512_set1_ps(b[c * bsj]);
#pragma GCC unroll 4
      for (int r = 0; r < R; ++r) acc[r][c] = _mm512_fmadd_ps(av[r], bv, acc[r][c]);
    }
  }
#pragma GCC unroll 8
  for (int c = 0; c < NR; ++c)
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) {
      const __mmask16 mask = r + 1 == R ? last : kAll;
      const std::int64_t off = i0 + r * kLanes + (j0 + c) * g.ldc;
      float* cp = g.c + off;
      const float* bias = g.bias == nullptr ? nullptr : g.bias + i0 + r * kLanes;
      const float* gate = g.gate == nullptr ? nullptr : g.gate + off;
      _mm512_mask_storeu_ps(cp, mask, finish<O>(acc[r][c], mask, cp, bias, gate));
    }
}

template <int R, GemmOut O>
void tile_cols(const GemmArgs& g, std::int64_t i0, std::int64_t j0, std::int64_t cols,
               __mmask16 last) {
  switch (cols) {
    case 8:
      return tile<R, 8, O>(g, i0, j0, last);
    case 7:
      return tile<R, 7, O>(g, i0, j0, last);
    case 6:
      return tile<R, 6, O>(g, i0, j0, last);
    case 5:
      return tile<R, 5, O>(g, i0, j0, last);
    case 4:
      return tile<R, 4, O>(g, i0, j0, last);
    case 3:
      return tile<R, 3, O>(g, i0, j0, last);
    case 2:
      return tile<R, 2, O>(g, i0, j0, last);
    default:
      return tile<R, 1, O>(g, i0, j0, last);
  }
}

// A 64-row product with B read down its columns (a 64-wide layer's forward or dL/dx): one
// tile of four registers (all 64 rows) by 5 columns, 20 accumulators. Per step of p it loads
// each broadcast of B once for 64 rows instead of twice for two 32-row tiles; measured on
// the development machine 3.79 us against 4.09 us for 64 x 100 x 64. (The weight gradient,
// whose B is read across, measured no gain and keeps the 32 x 8 tile.)
template <GemmOut O>
void rows64(const GemmArgs& g) {
  constexpr std::int64_t kCols = 5;
  constexpr auto kAll = static_cast<__mmask16>(0xFFFF);
  std::int64_t j0 = 0;
  for (; j0 + kCols <= g.n; j0 += kCols) tile<4, kCols, O>(g, 0, j0, kAll);
  switch (g.n - j0) {
    case 4:
      return tile<4, 4, O>(g, 0, j0, kAll);
    case 3:
      return tile<4, 3, O>(g, 0, j0, kAll);
    case 2:
      return tile<4, 2, O>(g, 0, j0, kAll);
    case 1:
      return tile<4, 1, O>(g, 0, j0, kAll);
    default:
      return;
  }
}

// Row blocks of 32 (two registers); a remainder of at most 16 rows after a full block joins
// it as one block of three registers (a 100-row layer is 32 + 32 + 36, not 32 x 3 + 4: a
// one-register tile costs nearly as much per column as a two-register one).
// Not inlined into run(): inlined there next to the few-row paths, GCC 12 compiled the
// weight gradient's tiles 20 % slower (256 x 256 x 256: 196 us against 157 us).
template <GemmOut O>
[[gnu::noinline]] void general(const GemmArgs& g) {
  if (g.m == 64 && g.bsp == 1) return rows64<O>(g);
  for (std::int64_t j0 = 0; j0 < g.n; j0 += kTileCols) {
    const std::int64_t cols = std::min<std::int64_t>(kTileCols, g.n - j0);
    for (std::int64_t i0 = 0; i0 < g.m;) {
      const std::int64_t left = g.m - i0;
      if (left > kTileRows && left <= kTileRows + kLanes) {
        tile_cols<3, O>(g, i0, j0, cols, lanes(left - kTileRows));
        i0 = g.m;
      } else if (left > kLanes) {
        const std::int64_t rows = std::min<std::int64_t>(kTileRows, left);
        tile_cols<2, O>(g, i0, j0, cols, lanes(rows - kLanes));
        i0 += rows;
      } else {
        tile_cols<1, O>(g, i0, j0, cols, lanes(left));
        i0 = g.m;
      }
    }
  }
}

// m == 1 with B's columns adjacent (bsj == 1, the weight gradient of a one-output layer):
// 16 columns per register, the same FMA chain over p as the general tile, which would use
// one lane in 16 here. NB registers (16 NB columns) run side by side so that NB chains are in
// flight; each column's chain is the same whatever NB.
template <GemmOut O, int NB>
void row_vector_block(const GemmArgs& g, std::int64_t j0) {
  __mmask16 mask[NB];
  __m512 acc[NB];
#pragma GCC unroll 16
  for (int c = 0; c < NB; ++c) {
    const std::int64_t left = g.n - j0 - c * kLanes;
    mask[c] = lanes(left > kLanes ? kLanes : left);
    acc[c] = _mm512_setzero_ps();
  }
  const float* b = g.b + j0;
  for (std::int64_t p = 0; p < g.k; ++p, b += g.bsp) {
    const __m512 a = _mm512_set1_ps(g.a[p * g.lda]);
#pragma GCC unroll 16
    for (int c = 0; c < NB; ++c)
      acc[c] = _mm512_fmadd_ps(a, _mm512_maskz_loadu_ps(mask[c], b + c * kLanes), acc[c]);
  }
  for (int c = 0; c < NB; ++c) {
    const std::int64_t jc = j0 + c * kLanes;
    float* cp = g.c + jc * g.ldc;
    if (g.ldc == 1) {
      _mm512_mask_storeu_ps(cp, mask[c], finish<O>(acc[c], mask[c], cp, nullptr, nullptr));
    } else {  // a strided row of C: the same sums, stored one by one
      alignas(64) float v[kLanes];
      _mm512_store_ps(v, acc[c]);
      for (std::int64_t j = 0; j < std::min<std::int64_t>(kLanes, g.n - jc); ++j)
        cp[j * g.ldc] = O == GemmOut::kAdd ? cp[j * g.ldc] + v[j] : 0.0f + v[j];
    }
  }
}

// 256 columns (one row of B's 1 KiB of floats per p, read once) while they last, then 64,
// then 16 at a time.
template <GemmOut O>
void row_vector_out(const GemmArgs& g) {
  std::int64_t j0 = 0;
  for (; j0 + 16 * kLanes <= g.n; j0 += 16 * kLanes) row_vector_block<O, 16>(g, j0);
  for (; j0 + 4 * kLanes <= g.n; j0 += 4 * kLanes) row_vector_block<O, 4>(g, j0);
  for (; j0 < g.n; j0 += kLanes) row_vector_block<O, 1>(g, j0);
}

// m == 1, contiguous A and B columns: C(0, j) = a . B(:, j) with 16 partial sums over p
// (p = l, l + 16, ...) and _mm512_reduce_add_ps's fixed tree. kCols columns share each load
// of a, and each has its own chain, so the sums do not depend on how columns are grouped. The
// general tile would use one lane in 16 here (a critic's output layer).
template <GemmOut O, int kCols>
void row_times_columns(const GemmArgs& g, std::int64_t j0) {
  __m512 acc[kCols];
#pragma GCC unroll 8
  for (int c = 0; c < kCols; ++c) acc[c] = _mm512_setzero_ps();
  for (std::int64_t p = 0; p < g.k; p += kLanes) {
    const __mmask16 mask = lanes(g.k - p);
    const __m512 av = _mm512_maskz_loadu_ps(mask, g.a + p);
#pragma GCC unroll 8
    for (int c = 0; c < kCols; ++c)
      acc[c] = _mm512_fmadd_ps(av, _mm512_maskz_loadu_ps(mask, g.b + (j0 + c) * g.bsj + p), acc[c]);
  }
  for (int c = 0; c < kCols; ++c) {
    const float s = _mm512_reduce_add_ps(acc[c]);
    float& out = g.c[(j0 + c) * g.ldc];
    if constexpr (O == GemmOut::kStore) {
      out = 0.0f + s;
    } else if constexpr (O == GemmOut::kAdd) {
      out = out + s;
    } else {
      const float v = s + g.bias[0];
      out = O == GemmOut::kBiasRelu ? std::max(v, 0.0f) : v;
    }
  }
}

// Eight columns at a time (eight independent FMA chains cover the FMA latency), then one.
template <GemmOut O>
void row_times_matrix(const GemmArgs& g) {
  std::int64_t j0 = 0;
  for (; j0 + 8 <= g.n; j0 += 8) row_times_columns<O, 8>(g, j0);
  for (; j0 < g.n; ++j0) row_times_columns<O, 1>(g, j0);
}

void transpose16(const float* s, std::int64_t lds, float* d, std::int64_t ldd);

// At most 4 rows with B read down its columns (a layer of 1 to 4 outputs, or dL/dx for a
// few inputs), where the general tile would use 4 or fewer of its 16 lanes: 16 columns of B
// are transposed into a stack buffer, so that one register holds 16 columns' sums of one row.
// Each sum is the tile's FMA chain over p from 0 (a * b commutes), so the bits are the same.
constexpr std::int64_t kFewRows = 4, kFewRowsMaxK = 512;

// sums[i * 16 + c] = sum_p A(i, p) bt[p * 16 + c] for i < M: the M chains side by side
// (one FMA chain alone waits on its own latency), each the same chain as alone.
template <int M>
void few_row_sums(const float* a, std::int64_t lda, const float* bt, std::int64_t k, float* sums) {
  __m512 acc[M];
#pragma GCC unroll 4
  for (int i = 0; i < M; ++i) acc[i] = _mm512_setzero_ps();
  for (std::int64_t p = 0; p < k; ++p) {
    const __m512 b = _mm512_load_ps(bt + p * kLanes);
#pragma GCC unroll 4
    for (int i = 0; i < M; ++i) acc[i] = _mm512_fmadd_ps(_mm512_set1_ps(a[i + p * lda]), b, acc[i]);
  }
#pragma GCC unroll 4
  for (int i = 0; i < M; ++i) _mm512_store_ps(sums + i * kLanes, acc[i]);
}

template <GemmOut O>
void few_rows(const GemmArgs& g) {
  alignas(64) float bt[kFewRowsMaxK * kLanes];  // bt[p * 16 + c] = B(p, j0 + c)
  alignas(64) float all_sums[kFewRows * kLanes];
  const std::int64_t k = g.k;
  for (std::int64_t j0 = 0; j0 < g.n; j0 += kLanes) {
    const std::int64_t w = std::min<std::int64_t>(kLanes, g.n - j0);
    const float* b = g.b + j0 * g.bsj;
    std::int64_t p0 = 0;
    if (w == kLanes)
      for (; p0 + kLanes <= k; p0 += kLanes) transpose16(b + p0, g.bsj, bt + p0 * kLanes, kLanes);
    for (std::int64_t p = p0; p < k; ++p)
      for (std::int64_t c = 0; c < kLanes; ++c)
        bt[p * kLanes + c] = c < w ? b[p + c * g.bsj] : 0.0f;
    switch (g.m) {
      case 1:
        few_row_sums<1>(g.a, g.lda, bt, k, all_sums);
        break;
      case 2:
        few_row_sums<2>(g.a, g.lda, bt, k, all_sums);
        break;
      case 3:
        few_row_sums<3>(g.a, g.lda, bt, k, all_sums);
        break;
      default:
        few_row_sums<4>(g.a, g.lda, bt, k, all_sums);
        break;
    }
    for (std::int64_t i = 0; i < g.m; ++i) {
      const float* sums = all_sums + i * kLanes;
      // finish<O>'s arithmetic, one column at a time (C's row is strided)
      for (std::int64_t c = 0; c < w; ++c) {
        const std::int64_t off = i + (j0 + c) * g.ldc;
        float& out = g.c[off];
        const float s = sums[c];
        if constexpr (O == GemmOut::kStore) {
          out = 0.0f + s;
        } else if constexpr (O == GemmOut::kStoreReluGate) {
          out = g.gate[off] > 0.0f ? 0.0f + s : 0.0f;
        } else if constexpr (O == GemmOut::kAdd) {
          out = out + s;
        } else {
          const float v = s + g.bias[i];
          if constexpr (O == GemmOut::kBiasRelu) {
            out = 0.0f > v ? 0.0f : v;  // _mm512_max_ps(0, v): v when NaN or a zero
          } else {
            out = v;
          }
        }
      }
    }
  }
}

template <GemmOut O>
void run(const GemmArgs& g) {
  if constexpr (O == GemmOut::kStore || O == GemmOut::kAdd) {
    if (g.m == 1 && g.bsj == 1) return row_vector_out<O>(g);
    // a weight gradient of a few rows: the same, row by row
    if (g.m <= kFewRows && g.bsj == 1) {
      for (std::int64_t i = 0; i < g.m; ++i) {
        GemmArgs r = g;
        r.m = 1;
        r.a = g.a + i;
        r.c = g.c + i;
        row_vector_out<O>(r);
      }
      return;
    }
  }
  if constexpr (O != GemmOut::kStoreReluGate) {
    if (g.m == 1 && g.bsp == 1 && g.lda == 1 && g.k >= kLanes) return row_times_matrix<O>(g);
  }
  if (g.m <= kFewRows && g.bsp == 1 && g.k >= kLanes && g.k <= kFewRowsMaxK) return few_rows<O>(g);
  general<O>(g);
}

// A 16 x 16 block: 16 columns of src (16 floats each) in, 16 columns of dst out. Four rounds
// of lane shuffles: pairs of elements, pairs of pairs, then 128-bit quarters twice.
void transpose16(const float* s, std::int64_t lds, float* d, std::int64_t ldd) {
  __m512 r[16], t[16];
#pragma GCC unroll 16
  for (int i = 0; i < 16; ++i) r[i] = _mm512_loadu_ps(s + i * lds);
#pragma GCC unroll 8
  for (int i = 0; i < 16; i += 2) {
    t[i] = _mm512_unpacklo_ps(r[i], r[i + 1]);
    t[i + 1] = _mm512_unpackhi_ps(r[i], r[i + 1]);
  }
#pragma GCC unroll 4
  for (int i = 0; i < 16; i += 4) {
    r[i] = _mm512_shuffle_ps(t[i], t[i + 2], 0x44);
    r[i + 1] = _mm512_shuffle_ps(t[i], t[i + 2], 0xEE);
    r[i + 2] = _mm512_shuffle_ps(t[i + 1], t[i + 3], 0x44);
    r[i + 3] = _mm512_shuffle_ps(t[i + 1], t[i + 3], 0xEE);
  }
#pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
    t[i] = _mm512_shuffle_f32x4(r[i], r[i + 4], 0x88);
    t[i + 4] = _mm512_shuffle_f32x4(r[i], r[i + 4], 0xDD);
    t[i + 8] = _mm512_shuffle_f32x4(r[i + 8], r[i + 12], 0x88);
    t[i + 12] = _mm512_shuffle_f32x4(r[i + 8], r[i + 12], 0xDD);
  }
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) {
    r[i] = _mm512_shuffle_f32x4(t[i], t[i + 8], 0x88);
    r[i + 8] = _mm512_shuffle_f32x4(t[i], t[i + 8], 0xDD);
  }
#pragma GCC unroll 16
  for (int i = 0; i < 16; ++i) _mm512_storeu_ps(d + i * ldd, r[i]);
}

void transpose_impl(const float* src, std::int64_t rows, std::int64_t cols, std::int64_t lds,
                    float* dst, std::int64_t ldd) {
  const std::int64_t r16 = rows - rows % kLanes, c16 = cols - cols % kLanes;
  // 32 x 32 super-blocks: with a leading dimension of 256 floats (1 KiB) the 16 rows a block
  // writes fall into a few L1 sets, and a sweep over a whole 256-wide row of blocks evicts
  // them before they are complete (256 x 256 in a bench harness: 13 us in plain block order,
  // 4 us in super-blocks).
  constexpr std::int64_t kSuper = 2 * kLanes;
  for (std::int64_t jb = 0; jb < c16; jb += kSuper)
    for (std::int64_t ib = 0; ib < r16; ib += kSuper)
      for (std::int64_t j = jb; j < std::min(c16, jb + kSuper); j += kLanes)
        for (std::int64_t i = ib; i < std::min(r16, ib + kSuper); i += kLanes)
          transpose16(src + i + j * lds, lds, dst + j + i * ldd, ldd);
  // The edges (rows or columns beyond the last multiple of 16), element by element.
  for (std::int64_t j = 0; j < cols; ++j)
    for (std::int64_t i = j < c16 ? r16 : 0; i < rows; ++i) dst[j + i * ldd] = src[i + j * lds];
}

#else  // portable: the same fused chains, one element at a time

void transpose_impl(const float* src, std::int64_t rows, std::int64_t cols, std::int64_t lds,
                    float* dst, std::int64_t ldd) {
  for (std::int64_t j = 0; j < cols; ++j)
    for (std::int64_t i = 0; i < rows; ++i) dst[j + i * ldd] = src[i + j * lds];
}

template <GemmOut O>
void run(const GemmArgs& g) {
  for (std::int64_t j = 0; j < g.n; ++j)
    for (std::int64_t i = 0; i < g.m; ++i) {
      float s = 0.0f;
      for (std::int64_t p = 0; p < g.k; ++p)
        s = std::fma(g.a[i + p * g.lda], g.b[p * g.bsp + j * g.bsj], s);
      float& out = g.c[i + j * g.ldc];
      if constexpr (O == GemmOut::kStore) {
        out = 0.0f + s;
      } else if constexpr (O == GemmOut::kStoreReluGate) {
        out = g.gate[i + j * g.ldc] > 0.0f ? 0.0f + s : 0.0f;
      } else if constexpr (O == GemmOut::kAdd) {
        out = out + s;
      } else {
        const float v = s + g.bias[i];
        out = O == GemmOut::kBiasRelu ? std::max(v, 0.0f) : v;
      }
    }
}

#endif

}  // namespace

void transpose(const float* src, std::int64_t rows, std::int64_t cols, std::int64_t lds, float* dst,
               std::int64_t ldd) {
  transpose_impl(src, rows, cols, lds, dst, ldd);
}

void gemm(const GemmArgs& g, GemmOut out) {
  if (g.m <= 0 || g.n <= 0) return;
  switch (out) {
    case GemmOut::kStore:
      return run<GemmOut::kStore>(g);
    case GemmOut::kStoreReluGate:
      return run<GemmOut::kStoreReluGate>(g);
    case GemmOut::kAdd:
      return run<GemmOut::kAdd>(g);
    case GemmOut::kBias:
      return run<GemmOut::kBias>(g);
    case GemmOut::kBiasRelu:
      return run<GemmOut::kBiasRelu>(g);
  }
}

}  // namespace rlx::nn
