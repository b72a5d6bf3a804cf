// core/nn/gemm against an independent double-precision product, for every output mode, the
// tile edges (rows 1 to 50, 100 and 200; columns not multiples of 8) and both B layouts; and
// the determinism promises: the result of a column does not depend on the batch it is in,
// and one call gives the same bits as the next.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "core/nn/gemm.hpp"
#include "core/random/rng.hpp"

namespace {

using rlx::nn::gemm;
using rlx::nn::GemmArgs;
using rlx::nn::GemmOut;

struct Problem {
  int m, n, k;
  bool nt;  // B given transposed (bsp = n, bsj = 1), as for a weight gradient
  std::vector<float> a, b, bias, gate, c0;
};

Problem make(int m, int n, int k, bool nt, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Problem p{m, n, k, nt, {}, {}, {}, {}, {}};
  auto fill = [&](std::vector<float>& v, std::size_t size) {
    v.resize(size);
    for (auto& x : v) x = u(gen);
  };
  fill(p.a, static_cast<std::size_t>(m) * k);
  fill(p.b, static_cast<std::size_t>(k) * n);
  fill(p.bias, static_cast<std::size_t>(m));
  fill(p.gate, static_cast<std::size_t>(m) * n);
  fill(p.c0, static_cast<std::size_t>(m) * n);
  return p;
}

float b_at(const Problem& p, int q, int j) {
  return p.nt ? p.b[static_cast<std::size_t>(q) * p.n + j]
              : p.b[static_cast<std::size_t>(j) * p.k + q];
}

std::vector<float> run(const Problem& p, GemmOut out, int n_cols) {
  std::vector<float> c(p.c0.begin(), p.c0.begin() + static_cast<long>(p.m) * n_cols);
  GemmArgs g{.m = p.m,
             .n = n_cols,
             .k = p.k,
             .a = p.a.data(),
             .lda = p.m,
             .b = p.b.data(),
             .bsp = p.nt ? p.n : 1,
             .bsj = p.nt ? 1 : p.k,
             .c = c.data(),
             .ldc = p.m,
             .bias = p.bias.data(),
             .gate = p.gate.data()};
  gemm(g, out);
  return c;
}

double expected(const Problem& p, GemmOut out, int i, int j) {
  double s = 0;
  for (int q = 0; q < p.k; ++q)
    s += double(p.a[static_cast<std::size_t>(q) * p.m + i]) * b_at(p, q, j);
  const std::size_t ij = static_cast<std::size_t>(j) * p.m + i;
  switch (out) {
    case GemmOut::kStore:
      return s;
    case GemmOut::kStoreReluGate:
      return p.gate[ij] > 0 ? s : 0.0;
    case GemmOut::kAdd:
      return p.c0[ij] + s;
    case GemmOut::kBias:
      return s + p.bias[static_cast<std::size_t>(i)];
    case GemmOut::kBiasRelu:
      return std::max(0.0, s + p.bias[static_cast<std::size_t>(i)]);
  }
  return 0;
}

}  // namespace

TEST_CASE("gemm matches a double-precision product for every mode, shape edge and layout",
          "[nn][gemm]") {
  const GemmOut modes[] = {GemmOut::kStore, GemmOut::kStoreReluGate, GemmOut::kAdd, GemmOut::kBias,
                           GemmOut::kBiasRelu};
  unsigned seed = 1;
  for (const int m : {1, 2, 15, 16, 17, 33, 48, 50, 64, 100, 200})
    for (const int n : {1, 5, 8, 13})
      for (const int k : {1, 3, 16, 37, 64})
        for (const bool nt : {false, true}) {
          const Problem p = make(m, n, k, nt, seed++);
          for (const GemmOut out : modes) {
            const std::vector<float> c = run(p, out, n);
            double worst = 0;
            for (int j = 0; j < n; ++j)
              for (int i = 0; i < m; ++i) {
                const double e = expected(p, out, i, j);
                // float products of k terms of size <= 1: error well under k * 2^-23 * k
                worst = std::max(worst, std::abs(c[static_cast<std::size_t>(j) * m + i] - e));
              }
            INFO("m " << m << " n " << n << " k " << k << " nt " << nt << " mode "
                      << static_cast<int>(out));
            CHECK(worst < 1e-5 * (k + 1));
          }
        }
}

TEST_CASE("gemm: a column's bits do not depend on the batch, and calls repeat exactly",
          "[nn][gemm]") {
  for (const int m : {1, 4, 64, 100})
    for (const GemmOut out : {GemmOut::kBiasRelu, GemmOut::kStoreReluGate, GemmOut::kAdd}) {
      const Problem p = make(m, 100, 64, false, 7);
      const std::vector<float> all = run(p, out, 100);
      const std::vector<float> first3 = run(p, out, 3);
      for (int i = 0; i < 3 * m; ++i)
        CHECK(first3[static_cast<std::size_t>(i)] == all[static_cast<std::size_t>(i)]);
      CHECK(run(p, out, 100) == all);
    }
}

TEST_CASE("transpose equals Eigen's transpose for block and edge shapes", "[nn][gemm]") {
  for (const auto& [rows, cols] : {std::pair{1, 1},
                                   {16, 16},
                                   {64, 64},
                                   {64, 4},
                                   {4, 64},
                                   {17, 33},
                                   {256, 256},
                                   {100, 37},
                                   {31, 16}}) {
    rlx::Rng rng(static_cast<std::uint64_t>(rows * 1000 + cols));
    Eigen::MatrixXf w(rows + 3, cols);  // leading dimension rows + 3: a block of a larger matrix
    for (Eigen::Index k = 0; k < w.size(); ++k) w(k) = static_cast<float>(rng.uniform(-1, 1));
    Eigen::MatrixXf t = Eigen::MatrixXf::Constant(cols + 2, rows, 7.0f);
    rlx::nn::transpose(w.data(), rows, cols, rows + 3, t.data(), cols + 2);
    CAPTURE(rows, cols);
    CHECK(t.topRows(cols) == w.topRows(rows).transpose());
    CHECK((t.bottomRows(2).array() == 7.0f).all());  // nothing written beyond cols rows
  }
}

// The header's promise, bit for bit: C(i, j) is one float FMA chain over p = 0, 1, ... from
// 0, then the mode's one operation. Every path is covered: the 64-row tile, the 32 x 8 tile
// with its 1- and 3-register edges, the few-row paths of both B layouts (16-column blocks and
// their partial last block) and their fallback above 512 terms. A one-output layer's
// forward (m = 1 with contiguous A, row_times_matrix) is held to its own promise: 16 chains,
// lane l over p = l, l + 16, ..., added by halving (lanes i and i + 8, then i + 4, i + 2,
// i + 1), the tree of _mm512_reduce_add_ps in GCC and clang.
TEST_CASE("gemm: every entry is the ordered FMA chain, on every path", "[nn][gemm]") {
  const GemmOut modes[] = {GemmOut::kStore, GemmOut::kStoreReluGate, GemmOut::kAdd, GemmOut::kBias,
                           GemmOut::kBiasRelu};
  unsigned seed = 100;
  for (const int m : {1, 2, 3, 4, 5, 17, 40, 64, 100})
    for (const int n : {1, 15, 16, 37, 300})
      for (const int k : {3, 16, 64, 600})
        for (const bool nt : {false, true}) {
          const Problem p = make(m, n, k, nt, seed++);
          for (const GemmOut out : modes) {
            const bool bsj1 = nt || k == 1, bsp1 = !nt || n == 1;
            const bool row_vector_out =
                m == 1 && bsj1 && (out == GemmOut::kStore || out == GemmOut::kAdd);
            const bool row_times_matrix =
                !row_vector_out && m == 1 && bsp1 && k >= 16 && out != GemmOut::kStoreReluGate;
            const std::vector<float> c = run(p, out, n);
            int wrong = 0;
            for (int j = 0; j < n; ++j)
              for (int i = 0; i < m; ++i) {
                float s = 0.0f;
                if (row_times_matrix) {
                  float lane[16] = {};
                  for (int q = 0; q < k; ++q)
                    lane[q % 16] =
                        std::fma(p.a[static_cast<std::size_t>(q)], b_at(p, q, j), lane[q % 16]);
                  for (int half = 8; half >= 1; half /= 2)
                    for (int l = 0; l < half; ++l) lane[l] = lane[l] + lane[l + half];
                  s = lane[0];
                } else {
                  for (int q = 0; q < k; ++q)
                    s = std::fma(p.a[static_cast<std::size_t>(q) * m + i], b_at(p, q, j), s);
                }
                const std::size_t ij = static_cast<std::size_t>(j) * m + i;
                const float bias = p.bias[static_cast<std::size_t>(i)];
                float e = 0.0f;
                switch (out) {
                  case GemmOut::kStore:
                    e = 0.0f + s;
                    break;
                  case GemmOut::kStoreReluGate:
                    e = p.gate[ij] > 0.0f ? 0.0f + s : 0.0f;
                    break;
                  case GemmOut::kAdd:
                    e = p.c0[ij] + s;
                    break;
                  case GemmOut::kBias:
                    e = s + bias;
                    break;
                  case GemmOut::kBiasRelu:
                    e = std::max(s + bias, 0.0f);
                    break;
                }
                wrong += c[ij] != e;
              }
            INFO("m " << m << " n " << n << " k " << k << " nt " << nt << " mode "
                      << static_cast<int>(out));
            CHECK(wrong == 0);
          }
        }
}
