// core/nn/zero_rows: the helpers against element-by-element definitions, and Mlp's backward
// with units that are inactive for the whole batch (their delta rows are zero and skipped)
// against the full products of core/nn/gemm, bit for bit, including the -0 and NaN cases
// the skip must not change.
#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/nn/gemm.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/zero_rows.hpp"
#include "core/random/rng.hpp"

using namespace rlx;
using namespace rlx::nn;
using Mf = Eigen::MatrixXf;

namespace {

bool is_set(const std::vector<std::uint16_t>& mask, Eigen::Index r) {
  return (mask[static_cast<std::size_t>(r / 16)] >> (r % 16)) & 1u;
}

// Same bits, NaN included (a NaN equals a NaN here).
bool same_bits(const Mf& a, const Mf& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (std::bit_cast<std::uint32_t>(a(k)) != std::bit_cast<std::uint32_t>(b(k)) &&
        !(std::isnan(a(k)) && std::isnan(b(k))))
      return false;
  return true;
}

Mf random_mf(Eigen::Index r, Eigen::Index c, Rng& rng) {
  Mf m(r, c);
  for (Eigen::Index k = 0; k < m.size(); ++k) m(k) = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

}  // namespace

TEST_CASE("zero_rows helpers match their element-by-element definitions", "[unit][nn]") {
  Rng rng(3);
  const Eigen::Index rows = 37, cols = 11, ld = 40;  // 37: a last mask word of 5 rows
  Mf x = random_mf(ld, cols, rng);
  const std::vector<Eigen::Index> zero = {0, 5, 16, 17, 31, 36};
  for (const auto r : zero)
    for (Eigen::Index j = 0; j < cols; ++j) x(r, j) = j % 2 == 0 ? 0.0f : -0.0f;
  x(38, 3) = 5.0f;  // below row 37: outside the matrix, must be ignored
  std::vector<std::uint16_t> mask(static_cast<std::size_t>(row_mask_words(rows)));
  const auto live = nonzero_rows(x.data(), rows, cols, ld, mask.data());
  CHECK(live == rows - static_cast<Eigen::Index>(zero.size()));
  for (Eigen::Index r = 0; r < rows; ++r)
    CHECK(is_set(mask, r) == (std::find(zero.begin(), zero.end(), r) == zero.end()));

  SECTION("a NaN makes its row nonzero") {
    x(16, 4) = std::numeric_limits<float>::quiet_NaN();
    CHECK(nonzero_rows(x.data(), rows, cols, ld, mask.data()) == live + 1);
    CHECK(is_set(mask, 16));
  }

  SECTION("pack_rows and unpack_rows") {
    std::vector<float> packed(static_cast<std::size_t>(live * cols));
    pack_rows(x.data(), rows, cols, ld, mask.data(), packed.data());
    for (Eigen::Index j = 0, k = 0; j < cols; ++j)
      for (Eigen::Index r = 0; r < rows; ++r)
        if (is_set(mask, r)) CHECK(packed[static_cast<std::size_t>(k++)] == x(r, j));
    Mf stored = Mf::Constant(ld, cols, 9.0f);
    unpack_rows(packed.data(), rows, cols, mask.data(), stored.data(), ld, false);
    Mf want = x;
    for (const auto r : zero) want.row(r).setZero();  // +0, not the -0 of x
    want.bottomRows(ld - rows).setConstant(9.0f);     // rows beyond the matrix untouched
    CHECK(same_bits(stored, want));
    // add: a skipped row gets dst + 0, which turns a -0 of dst into +0
    Mf dst = random_mf(ld, cols, rng);
    dst(5, 2) = -0.0f;
    Mf added = dst;
    unpack_rows(packed.data(), rows, cols, mask.data(), added.data(), ld, true);
    Mf want_add = dst;
    want_add.topRows(rows) += want.topRows(rows);
    CHECK(same_bits(added, want_add));
    CHECK(!std::signbit(added(5, 2)));
  }

  SECTION("all_finite, over all rows or over the rows a mask skips") {
    CHECK(all_finite(x.data(), rows, cols, ld));
    x(39, 0) = std::numeric_limits<float>::infinity();  // outside: ignored
    CHECK(all_finite(x.data(), rows, cols, ld));
    x(6, 7) = -std::numeric_limits<float>::infinity();  // a kept row
    CHECK_FALSE(all_finite(x.data(), rows, cols, ld));
    CHECK(all_finite(x.data(), rows, cols, ld, mask.data()));
    x(17, 2) = std::numeric_limits<float>::quiet_NaN();  // a skipped row
    CHECK_FALSE(all_finite(x.data(), rows, cols, ld, mask.data()));
  }

  SECTION("keep_columns") {
    Mf m = random_mf(7, 37, rng);
    Mf before = m;
    keep_columns(m.data(), 7, 37, 7, mask.data());
    for (Eigen::Index j = 0, k = 0; j < 37; ++j)
      if (is_set(mask, j)) CHECK(m.col(k++) == before.col(j));
  }
}

TEST_CASE("zero_rows helpers over more than 256 rows (two groups of mask words)", "[unit][nn]") {
  Rng rng(4);
  const Eigen::Index rows = 300, cols = 5;
  Mf x = random_mf(rows, cols, rng);
  const std::vector<Eigen::Index> zero = {0, 255, 256, 271, 299};
  for (const auto r : zero) x.row(r).setZero();
  std::vector<std::uint16_t> mask(static_cast<std::size_t>(row_mask_words(rows)));
  CHECK(nonzero_rows(x.data(), rows, cols, rows, mask.data()) ==
        rows - static_cast<Eigen::Index>(zero.size()));
  for (Eigen::Index r = 0; r < rows; ++r)
    CHECK(is_set(mask, r) == (std::find(zero.begin(), zero.end(), r) == zero.end()));
  std::vector<float> packed(static_cast<std::size_t>(rows * cols));
  pack_rows(x.data(), rows, cols, rows, mask.data(), packed.data());
  Mf back = Mf::Constant(rows, cols, 1.0f);
  unpack_rows(packed.data(), rows, cols, mask.data(), back.data(), rows, false);
  CHECK(same_bits(back, x));
  CHECK(all_finite(x.data(), rows, cols, rows, mask.data()));
  x(271, 4) = std::numeric_limits<float>::infinity();  // a skipped row of the second group
  CHECK_FALSE(all_finite(x.data(), rows, cols, rows, mask.data()));
  CHECK_FALSE(all_finite(x.data(), rows, cols, rows));
  x(271, 4) = 0.0f;
  x(290, 1) = std::numeric_limits<float>::quiet_NaN();  // a kept row: only the full check sees it
  CHECK(all_finite(x.data(), rows, cols, rows, mask.data()));
  CHECK_FALSE(all_finite(x.data(), rows, cols, rows));
}

namespace {

// A 6-130-140-2 ReLU network (Mlp skips zero rows in layers of at least 128 x 128) whose
// second layer has 20 units that no sample activates (their biases are -1e3), so that
// backward skips 20 of the 140 delta rows of that layer.
struct DeadUnits {
  Mlp<float> net{{6, 130, 140, 2}};
  Mf x;
  Mf dy;
  std::vector<Eigen::Index> dead = {0,  5,  17, 18, 19, 31,  47,  60,  61,  62,
                                    63, 64, 77, 90, 99, 100, 101, 127, 128, 139};
  DeadUnits() {
    Rng rng(11);
    net.init(Init::kDefault, rng);
    for (const auto u : dead) net.bias(1)(u) = -1e3f;
    x = random_mf(6, 33, rng);
    dy = random_mf(2, 33, rng);
  }
};

// The full products of layer 1's backward, as Mlp forms them without skipping rows.
Mf full_weight_grad(const Mlp<float>::Tape& tape, const Mf& c0, GemmOut out) {
  const Mf& delta = tape.delta[1];
  const Mf& in = tape.out[0];
  Mf c = c0;
  gemm({.m = delta.rows(),
        .n = in.rows(),
        .k = delta.cols(),
        .a = delta.data(),
        .lda = delta.rows(),
        .b = in.data(),
        .bsp = in.rows(),
        .bsj = 1,
        .c = c.data(),
        .ldc = c.rows()},
       out);
  return c;
}

Mf full_input_grad(const Mlp<float>& net, const Mlp<float>::Tape& tape) {
  const Mf wt = net.weight(1).transpose();
  const Mf& delta = tape.delta[1];
  Mf c(wt.rows(), delta.cols());
  gemm({.m = wt.rows(),
        .n = delta.cols(),
        .k = wt.cols(),
        .a = wt.data(),
        .lda = wt.rows(),
        .b = delta.data(),
        .bsp = 1,
        .bsj = delta.rows(),
        .c = c.data(),
        .ldc = c.rows(),
        .gate = tape.out[0].data()},
       GemmOut::kStoreReluGate);
  return c;
}

}  // namespace

TEST_CASE("backward skips zero delta rows with the full products' bits", "[unit][nn]") {
  DeadUnits d;
  Mlp<float>::Tape tape;
  d.net.forward_train(d.x, tape);
  for (const auto u : d.dead) REQUIRE((tape.out[1].row(u).array() == 0.0f).all());

  SECTION("set_grad (dL/dW stored) and dL/din") {
    d.net.set_grad(tape, d.dy);
    // The scan found the zero rows of delta (the 20 dead units and any the initialisation
    // left inactive): over the 1/16 that packing needs.
    REQUIRE(tape.live_rows.size() == 9);
    int skipped = 0;
    for (Eigen::Index r = 0; r < 140; ++r) {
      const bool zero = (tape.delta[1].row(r).array() == 0.0f).all();
      CHECK(is_set(tape.live_rows, r) == !zero);
      skipped += zero ? 1 : 0;
    }
    for (const auto u : d.dead) CHECK(!is_set(tape.live_rows, u));
    CHECK(skipped >= 20);
    const Mf dw = d.net.weight_grad(1);
    CHECK(same_bits(dw, full_weight_grad(tape, Mf::Zero(140, 130), GemmOut::kStore)));
    CHECK(same_bits(tape.delta[0], full_input_grad(d.net, tape)));
  }

  SECTION("backward (dL/dW added, a -0 in a skipped row becomes +0 as with the full sum)") {
    d.net.grad().setRandom();
    d.net.weight_grad(1)(5, 3) = -0.0f;
    const Mf before = d.net.weight_grad(1);
    d.net.backward(tape, d.dy);
    const Mf dw = d.net.weight_grad(1);
    CHECK(same_bits(dw, full_weight_grad(tape, before, GemmOut::kAdd)));
    CHECK(!std::signbit(dw(5, 3)));
    CHECK(same_bits(tape.delta[0], full_input_grad(d.net, tape)));
  }

  SECTION("backward: a sum that underflows to -0, added to a -0, stays -0 as in the full sum") {
    // Products below the smallest subnormal round to a zero of their sign, so a kept row's sum
    // can be -0; the full product adds it as C + s, which keeps C = -0.
    d.net.weight(2).setConstant(1e-20f);
    tape.out[0].setConstant(-1e-30f);  // the layer's input as the tape holds it (finite)
    d.net.grad().setConstant(-0.0f);
    const Mf before = d.net.weight_grad(1);
    d.net.backward(tape, d.dy);
    const Mf dw = d.net.weight_grad(1);
    const Mf want = full_weight_grad(tape, before, GemmOut::kAdd);
    REQUIRE((want.array() == 0.0f).all());
    CHECK((want.array() == 0.0f &&
           want.unaryExpr([](float v) { return std::signbit(v) ? 1.0f : 0.0f; }).array() == 1.0f)
              .count() > 0);
    CHECK(same_bits(dw, want));
  }

  SECTION("add_input_gradient of some samples gives backward_input's bits") {
    const Mf dx = d.net.backward_input(tape, d.dy);
    const std::vector<Eigen::Index> picked = {1, 4, 5, 9, 20, 32};
    Mf dy_picked(2, static_cast<Eigen::Index>(picked.size()));
    for (std::size_t k = 0; k < picked.size(); ++k)
      dy_picked.col(static_cast<Eigen::Index>(k)) = d.dy.col(picked[k]);
    Mf dst = Mf::Zero(6, 33);
    d.net.add_input_gradient(tape, picked, dy_picked, 0, dst);
    for (const auto c : picked) CHECK(same_bits(dst.col(c), dx.col(c)));
  }

  SECTION("an infinite weight of a skipped unit spreads NaN as the full product does") {
    d.net.bias(0)(3) = 1e3f;                                          // unit 3 always on
    d.net.weight(1)(5, 3) = -std::numeric_limits<float>::infinity();  // dead unit 5 reads it
    d.net.forward_train(d.x, tape);
    REQUIRE((tape.out[1].row(5).array() == 0.0f).all());
    d.net.set_grad(tape, d.dy);
    const Mf want = full_input_grad(d.net, tape);
    REQUIRE(want.row(3).array().isNaN().all());
    CHECK(same_bits(tape.delta[0], want));
  }
}
