#pragma once
// Rows of zeros in a backward pass, and the packing that lets its two products skip them.
//
// Behind a ReLU, a unit that is inactive for every sample of a batch has a delta row of
// zeros; in SB3-sized critics about 30 % of the second hidden layer's units are (measured:
// Pendulum SAC 256-256, 31 %; 64-64, 31 %; TD3 64-64, 30 %). Such a row adds nothing to
//   dL/dW = delta in^T      (its row of dL/dW is zero), and
//   dL/din = W^T delta      (its term of the sum over units is zero),
// so Mlp::backward packs the other rows together and runs both products on them.
//
// Why the bits are unchanged (core/nn/gemm sums each entry as an FMA chain in order, then
// stores 0 + s, or adds C + s):
//  - dL/din skips terms x * (+-0) = +-0 of its chains. With x finite, adding such a term
//    leaves a partial sum as it was unless that sum is a zero, and then it can only change
//    its sign; later terms treat +0 and -0 alike except for that sign (an FMA whose exact
//    result is nonzero, an underflow included, rounds the same from either). So the two
//    chains end equal up to the sign of a zero sum, and the stored 0 + s is the same.
//  - dL/dW skips whole rows: a kept row is the same chain, and a skipped one, a chain of
//    exact zeros from +0, is +0, which is what the spread writes (or adds). Where dL/dW is
//    added to, the kept sums are formed from -0 (the exact identity of addition) so that
//    the spread adds the raw s; 0 + s would turn an s of -0 (an underflow) into +0.
//  - x must be finite: 0 x inf and 0 x NaN are NaN. Packing is used only when `in` and the
//    skipped rows of W are finite, so a NaN or an infinity spreads as it would.
#include <cstdint>

namespace rlx::nn {

// One bit per row, 16 rows per word: bit r of mask[c] is row 16 c + r.
constexpr std::int64_t row_mask_words(std::int64_t rows) { return (rows + 15) / 16; }

// Sets the bit of every row of x (rows x cols, column-major, leading dimension ld) that holds
// an entry other than +0 and -0 (a NaN is such an entry) and returns how many rows that is.
std::int64_t nonzero_rows(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                          std::uint16_t* mask);

// True when every entry of x (rows x cols, leading dimension ld) is finite; with a mask, only
// the rows whose bit is clear (the rows a packed product skips) are checked.
bool all_finite(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                const std::uint16_t* skipped_of = nullptr);

// dst (live x cols, leading dimension live) = the rows of x whose bit is set, in order.
void pack_rows(const float* x, std::int64_t rows, std::int64_t cols, std::int64_t ld,
               const std::uint16_t* mask, float* dst);

// The inverse for a product's result: row r of dst (rows x cols, leading dimension ldd) is
// the next row of packed (live x cols, leading dimension live) when r's bit is set and 0
// otherwise; with add, that is added to dst instead (dst + 0 where the bit is clear, which
// is what adding a zero row gives).
void unpack_rows(const float* packed, std::int64_t rows, std::int64_t cols,
                 const std::uint16_t* mask, float* dst, std::int64_t ldd, bool add);

// Moves the columns of m (rows x cols, leading dimension ld) whose bit is set to the front,
// in order (column j's bit is bit j % 16 of mask[j / 16]).
void keep_columns(float* m, std::int64_t rows, std::int64_t cols, std::int64_t ld,
                  const std::uint16_t* mask);

}  // namespace rlx::nn
