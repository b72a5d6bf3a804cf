#pragma once
// The float matrix product of the network layers, allocation-free and deterministic.
//
//   C(i, j) [=, +=] sum_{p < k} A(i, p) B(p, j)      (i < m, j < n)
//
// A is column-major, A(i, p) = a[i + p lda]; B is addressed by two strides, B(p, j) =
// b[p bsp + j bsj], so one kernel serves W x (bsp = 1), the weight gradient delta x^T
// (bsp = ld of x, bsj = 1). C is column-major with leading dimension ldc.
//
// Why not Eigen's product: at the learners' shapes (64 to 256 rows, batch 100 to 256) Eigen
// packs both operands on every call, blocks over k, and allocates its packing buffers on the
// heap beyond 128 KiB (256-256 layers at batch 256), which glibc hands back to the system
// after each product; Eigen's AVX-512 register tile (48 x 4) also wastes most of a 64-row
// layer. This kernel reads the operands in place (they fit in L2 at these sizes) with a
// 32 x 8 register tile (64 x 5 for a 64-row layer; 1 to 4 rows go through a transposed
// block of B instead) and never allocates.
//
// Determinism: every C(i, j) is a fused multiply-add chain over p = 0, 1, ..., k - 1 in that
// order starting from 0 (one rounding per step), whatever the shape, the batch or the
// position of (i, j) in a tile, except for m == 1 with bsp == 1 and lda == 1 (a row vector
// times a matrix, a one-output layer's forward), which sums 16 partial chains then adds
// them in a fixed tree. The instruction set is
// fixed at compile time (-march), nothing is read from the environment and nothing is
// threaded, so one binary on one machine always gives the same bits. A column of C never
// depends on the other columns, so a batch gives each sample the result it would get alone.
#include <cstdint>

namespace rlx::nn {

// What is done with the sum s = sum_p A(i, p) B(p, j) (a fresh chain from 0 in every case).
enum class GemmOut {
  kStore,          // C = s
  kStoreReluGate,  // C = gate(i, j) > 0 ? s : 0   (backward through ReLU; gate = its output)
  kAdd,            // C = C + s               (gradient accumulation)
  kBias,           // C = s + bias(i)         (a dense layer)
  kBiasRelu,       // C = max(s + bias(i), 0)  (NaN propagates, as Eigen's max(0) does)
};

struct GemmArgs {
  std::int64_t m = 0, n = 0, k = 0;
  const float* a = nullptr;
  std::int64_t lda = 0;
  const float* b = nullptr;
  std::int64_t bsp = 0, bsj = 0;
  float* c = nullptr;
  std::int64_t ldc = 0;
  const float* bias = nullptr;  // m entries, for kBias and kBiasRelu
  const float* gate = nullptr;  // m x n with leading dimension ldc, for kStoreReluGate
};

void gemm(const GemmArgs& g, GemmOut out);

// dst = src^T: src is rows x cols (column-major, leading dimension lds), dst cols x rows
// (leading dimension ldd). A copy, so exact. backward's W^T: with AVX-512, 16 x 16 blocks
// are transposed in registers (Eigen's assignment of a transpose reads one operand with a
// stride: 57 us for 256 x 256 on the development machine, this 6 us).
void transpose(const float* src, std::int64_t rows, std::int64_t cols, std::int64_t lds, float* dst,
               std::int64_t ldd);

}  // namespace rlx::nn
