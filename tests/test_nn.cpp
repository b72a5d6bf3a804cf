// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/nn/activation.hpp"
#include "core/nn/init.hpp"
#include "core/nn/loss.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"
#include "core/nn/param_ops.hpp"
#include "core/random/rng.hpp"

using namespace rlx;
using namespace rlx::nn;
using Md = Eigen::MatrixXd;
using Vd = Eigen::VectorXd;

namespace {

constexpr Activation kAllActivations[] = {Activation::kLinear, Activation::kRelu,
                                          Activation::kElu,    Activation::kSelu,
                                          Activation::kTanh,   Activation::kSigmoid};

// ||a - b|| / max(||a||, ||b||): the usual relative error of a whole gradient.
double rel_error(const Md& a, const Md& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale == 0.0 ? 0.0 : (a - b).norm() / scale;
}

// Entries drawn from U(lo, hi) but kept at least `gap` away from 0, where relu, elu and selu
// have kinks that a finite difference would straddle.
Md random_away_from_zero(Eigen::Index r, Eigen::Index c, Rng& rng, double lo = -3, double hi = 3,
                         double gap = 1e-2) {
  Md m(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) {
      double x;
      do x = rng.uniform(lo, hi);
      while (std::abs(x) < gap);
      m(i, j) = x;
    }
  return m;
}

Md random_matrix(Eigen::Index r, Eigen::Index c, Rng& rng, double lo = -1, double hi = 1) {
  Md m(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) m(i, j) = rng.uniform(lo, hi);
  return m;
}

// Central differences of a scalar function of a matrix argument.
Md numeric_gradient(const std::function<double(const Md&)>& f, Md x, double h = 1e-6) {
  Md g(x.rows(), x.cols());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double x0 = x(k);
    x(k) = x0 + h;
    const double fp = f(x);
    x(k) = x0 - h;
    const double fm = f(x);
    x(k) = x0;
    g(k) = (fp - fm) / (2 * h);
  }
  return g;
}

// Reference definitions written out independently of activation.cpp (Keras formulas).
double reference_activation(Activation a, double x) {
  switch (a) {
    case Activation::kLinear:
      return x;
    case Activation::kRelu:
      return x > 0 ? x : 0;
    case Activation::kElu:
      return x > 0 ? x : std::exp(x) - 1;
    case Activation::kSelu:
      return 1.0507009873554804934 * (x > 0 ? x : 1.6732632423543772848 * (std::exp(x) - 1));
    case Activation::kTanh:
      return std::tanh(x);
    case Activation::kSigmoid:
      return 1 / (1 + std::exp(-x));
  }
  return 0;
}

}  // namespace

TEST_CASE("activations match the Keras formulas", "[unit][nn]") {
  Rng rng(1);
  const Md x = random_matrix(5, 7, rng, -4, 4);
  for (const Activation a : kAllActivations) {
    INFO(to_string(a));
    Md y = x;
    apply_activation<double>(a, y);
    for (Eigen::Index k = 0; k < x.size(); ++k)
      CHECK(y(k) == Approx(reference_activation(a, x(k))).epsilon(1e-12).margin(1e-15));
    // The float path (vectorised tanh / logistic / expm1) agrees to float accuracy.
    Eigen::MatrixXf yf = x.cast<float>();
    apply_activation<float>(a, yf);
    CHECK((yf.cast<double>() - y).cwiseAbs().maxCoeff() < 1e-5);
  }
  CHECK(activation_from_name("selu") == Activation::kSelu);
  CHECK(to_string(Activation::kSigmoid) == "sigmoid");
  CHECK_THROWS_WITH(activation_from_name("swish"), Catch::Contains("elu, linear, relu"));
}

TEST_CASE("float elu and selu are within 2 ulp of expm1, every magnitude and odd shape",
          "[unit][nn]") {
  // 37 rows: two full 16-entry chunks and a partial one; values from -200 to 3, through
  // the series / exp boundary at |v| = 0.35 and down to 1e-30 (where expm1(v) = v).
  std::vector<float> values;
  for (float v = -200.0f; v < 3.0f; v += 0.0137f) values.push_back(v);
  for (float m = 1e-30f; m < 1.0f; m *= 1.7f) values.push_back(-m);
  for (const float b : {0.35f, -0.35f}) {
    values.push_back(std::nextafter(b, 0.0f));
    values.push_back(b);
    values.push_back(std::nextafter(b, 2 * b));
  }
  values.push_back(0.0f);
  values.push_back(-0.0f);
  const Eigen::Index rows = 37;
  const auto cols = static_cast<Eigen::Index>((values.size() + rows - 1) / rows);
  values.resize(static_cast<std::size_t>(rows * cols), -1.0f);
  const Eigen::MatrixXf x = Eigen::Map<const Eigen::MatrixXf>(values.data(), rows, cols);
  for (const Activation a : {Activation::kElu, Activation::kSelu}) {
    INFO(to_string(a));
    Eigen::MatrixXf y = x;
    apply_activation<float>(a, y);
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const double xd = x(k);
      const double scale = a == Activation::kSelu ? 1.0507009873554804934 : 1.0;
      const double alpha = a == Activation::kSelu ? 1.6732632423543772848 : 1.0;
      const double ref = scale * (xd > 0 ? xd : alpha * std::expm1(xd));
      const auto ref_f = static_cast<float>(ref);
      constexpr float kInf = std::numeric_limits<float>::infinity();
      const float ulp = std::max(std::fabs(std::nextafter(ref_f, kInf) - ref_f),
                                 std::fabs(std::nextafter(ref_f, -kInf) - ref_f));
      INFO("x = " << x(k) << ", got " << y(k) << ", expected " << ref);
      CHECK(std::fabs(static_cast<double>(y(k)) - ref) <= 2.0 * ulp);
    }
  }
  // NaN stays NaN; -inf gives -alpha (scaled).
  Eigen::MatrixXf special(2, 1);
  special << std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::infinity();
  apply_activation<float>(Activation::kElu, special);
  CHECK(std::isnan(special(0)));
  CHECK(special(1) == -1.0f);
}

TEST_CASE("activation derivatives match central differences", "[unit][nn]") {
  Rng rng(2);
  const Md x = random_away_from_zero(6, 9, rng);
  for (const Activation a : kAllActivations) {
    INFO(to_string(a));
    Md y = x;
    apply_activation<double>(a, y);
    Md g = Md::Ones(x.rows(), x.cols());
    multiply_by_derivative<double>(a, y, g);  // f'(x) from the output alone
    Md numeric(x.rows(), x.cols());
    const double h = 1e-6;
    for (Eigen::Index k = 0; k < x.size(); ++k)
      numeric(k) =
          (reference_activation(a, x(k) + h) - reference_activation(a, x(k) - h)) / (2 * h);
    CHECK(rel_error(g, numeric) < 1e-6);
  }
  // PyTorch's convention at relu's kink.
  Md y = Md::Zero(1, 1), g = Md::Ones(1, 1);
  multiply_by_derivative<double>(Activation::kRelu, y, g);
  CHECK(g(0, 0) == 0.0);
}

TEST_CASE("loss values and gradients", "[unit][nn]") {
  Rng rng(3);
  // |d| spread over (0.05, 3) so Huber and smooth L1 use both branches; no d near 0 or 1.
  Md target = random_matrix(2, 8, rng);
  Md d = random_away_from_zero(2, 8, rng, -3, 3, 0.05);
  for (Eigen::Index k = 0; k < d.size(); ++k)
    if (std::abs(std::abs(d(k)) - 1.0) < 0.05) d(k) *= 1.2;
  const Md pred = target + d;
  Md grad;
  const double n = 16;

  SECTION("mse") {
    const double v = mse_loss(pred, target, grad);
    CHECK(v == Approx(d.squaredNorm() / n));
    const auto f = [&](const Md& p) {
      Md g;
      return mse_loss(p, target, g);
    };
    CHECK(rel_error(grad, numeric_gradient(f, pred)) < 1e-6);
  }
  SECTION("mae") {
    const double v = mae_loss(pred, target, grad);
    CHECK(v == Approx(d.cwiseAbs().sum() / n));
    const auto f = [&](const Md& p) {
      Md g;
      return mae_loss(p, target, g);
    };
    CHECK(rel_error(grad, numeric_gradient(f, pred)) < 1e-6);
  }
  SECTION("huber and smooth L1 (delta = beta = 1 coincide)") {
    double expected = 0;
    for (Eigen::Index k = 0; k < d.size(); ++k) {
      const double a = std::abs(d(k));
      expected += a < 1 ? 0.5 * a * a : a - 0.5;
    }
    expected /= n;
    CHECK(huber_loss(pred, target, grad) == Approx(expected));
    const auto f = [&](const Md& p) {
      Md g;
      return huber_loss(p, target, g);
    };
    CHECK(rel_error(grad, numeric_gradient(f, pred)) < 1e-6);
    Md grad_sl1;
    CHECK(smooth_l1_loss(pred, target, grad_sl1) == Approx(expected));
    CHECK(rel_error(grad, grad_sl1) < 1e-15);
    CHECK(compute_loss(Loss::kHuber, pred, target, grad_sl1) == Approx(expected));
  }
  SECTION("huber and smooth L1 with delta = beta = 2 (they differ by a factor beta)") {
    const double hub = huber_loss(pred, target, grad, 2.0);
    const auto f = [&](const Md& p) {
      Md g;
      return huber_loss(p, target, g, 2.0);
    };
    CHECK(rel_error(grad, numeric_gradient(f, pred)) < 1e-6);
    const double sl1 = smooth_l1_loss(pred, target, grad, 2.0);
    const auto f2 = [&](const Md& p) {
      Md g;
      return smooth_l1_loss(p, target, g, 2.0);
    };
    CHECK(rel_error(grad, numeric_gradient(f2, pred)) < 1e-6);
    CHECK(hub == Approx(2.0 * sl1));  // PyTorch docs: huber(delta) = delta * smooth_l1(beta=delta)
  }
  SECTION("shape mismatch and names") {
    CHECK_THROWS_WITH(mse_loss(pred, Md(target.topRows(1)), grad),
                      Catch::Contains("2 x 8") && Catch::Contains("1 x 8"));
    CHECK(loss_from_name("smooth_l1") == Loss::kSmoothL1);
    CHECK_THROWS_AS(loss_from_name("l2"), std::invalid_argument);
  }
}

TEST_CASE("parameter layout: one flat vector W1 b1 W2 b2 ...", "[unit][nn]") {
  Mlp<double> net({3, 4, 2});
  CHECK(net.num_params() == 4 * 3 + 4 + 2 * 4 + 2);
  CHECK(net.grad().size() == net.num_params());
  net.params().setLinSpaced(net.num_params(), 0, static_cast<double>(net.num_params() - 1));
  CHECK(net.weight(0)(0, 0) == 0);
  CHECK(net.weight(0)(1, 0) == 1);  // column-major (out x in)
  CHECK(net.weight(0)(0, 1) == 4);
  CHECK(net.bias(0)(0) == 12);
  CHECK(net.weight(1)(0, 0) == 16);
  CHECK(net.bias(1)(1) == 25);
  // A copy is independent (the views are made on demand, not stored).
  Mlp<double> copy = net;
  copy.weight(0)(0, 0) = 42;
  CHECK(net.weight(0)(0, 0) == 0);
  CHECK(copy.params()(0) == 42);
  CHECK(net.describe() == "3-4-2 relu/linear");
}

TEST_CASE("forward equals the layer formula, batch columns are independent", "[unit][nn]") {
  Rng rng(4);
  Mlp<double> net({3, 5, 2}, Activation::kTanh, Activation::kTanh);
  net.init(Init::kDefault, rng);
  const Md x = random_matrix(3, 4, rng);
  Mlp<double>::Workspace ws;
  const Md y = net.forward(x, ws);
  Md h = net.weight(0) * x;
  h.colwise() += net.bias(0);
  h = h.array().tanh().matrix();
  Md expected = net.weight(1) * h;
  expected.colwise() += net.bias(1);
  expected = expected.array().tanh().matrix();
  CHECK(rel_error(y, expected) < 1e-14);
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const Vd xj = x.col(j);
    const Md yj = net.forward(xj, ws);  // a batch of one is a column vector
    CHECK(rel_error(yj, y.col(j)) < 1e-14);
  }
  // The training path computes the same output.
  Mlp<double>::Tape tape;
  CHECK(rel_error(net.forward_train(x, tape), y) < 1e-15);
}

TEST_CASE("network parameter and input gradients match central differences", "[unit][nn]") {
  for (const Activation hidden : kAllActivations)
    for (const Activation output : {Activation::kLinear, Activation::kTanh}) {
      INFO(to_string(hidden) << " hidden, " << to_string(output) << " output");
      Rng rng(5);
      // Three weight layers, batch 4.
      Mlp<double> net({3, 6, 5, 2}, hidden, output);
      net.init(Init::kGlorotUniform, rng);
      // Non-zero biases so that no pre-activation sits exactly at a kink.
      for (int l = 0; l < net.num_layers(); ++l)
        net.bias(l) = random_matrix(net.bias(l).size(), 1, rng, -0.3, 0.3);
      const Md x = random_matrix(3, 4, rng);
      // L = sum(R .* y) for a fixed random R, so dL/dy = R.
      const Md R = random_matrix(2, 4, rng);
      Mlp<double>::Workspace ws;
      const auto loss_at_params = [&](const Md& p) {
        Mlp<double> n2 = net;
        n2.set_params(Vd(p));
        return (R.array() * n2.forward(x, ws).array()).sum();
      };
      const auto loss_at_input = [&](const Md& xi) {
        return (R.array() * net.forward(xi, ws).array()).sum();
      };

      Mlp<double>::Tape tape;
      net.forward_train(x, tape);
      net.zero_grad();
      const Md dx = net.backward(tape, R);
      const Md num_p = numeric_gradient(loss_at_params, Md(net.params()));
      const Md num_x = numeric_gradient(loss_at_input, x);
      CHECK(rel_error(Md(net.grad()), num_p) < 1e-6);
      CHECK(rel_error(dx, num_x) < 1e-6);

      // backward accumulates: a second call doubles the gradient; backward_input leaves it.
      const Vd g1 = net.grad();
      net.backward(tape, R);
      CHECK(rel_error(Md(net.grad()), Md(2 * g1)) < 1e-15);
      const Md dx2 = net.backward_input(tape, R);
      CHECK(rel_error(dx2, dx) < 1e-15);
      CHECK(rel_error(Md(net.grad()), Md(2 * g1)) < 1e-15);
    }
}

TEST_CASE("float network gradients agree with the double network", "[unit][nn]") {
  Rng rng(6);
  Mlp<double> nd({7, 32, 32, 1}, Activation::kRelu);
  nd.init(Init::kDefault, rng);
  Mlp<float> nf({7, 32, 32, 1}, Activation::kRelu);
  nf.set_params(nd.params().cast<float>());
  for (const Eigen::Index batch : {1, 16}) {
    const Md x = random_matrix(7, batch, rng);
    const Md dy = random_matrix(1, batch, rng);
    Mlp<double>::Tape td;
    Mlp<float>::Tape tf;
    nd.zero_grad();
    nf.zero_grad();
    nd.forward_train(x, td);
    nf.forward_train(x.cast<float>(), tf);
    const Md dxd = nd.backward(td, dy);
    const Eigen::MatrixXf dxf = nf.backward(tf, dy.cast<float>());
    CHECK(rel_error(dxf.cast<double>(), dxd) < 1e-5);
    CHECK(rel_error(Md(nf.grad().cast<double>()), Md(nd.grad())) < 1e-5);
  }
}

TEMPLATE_TEST_CASE("add_input_gradient gives each chosen sample backward_input's bits",
                   "[unit][nn]", float, double) {
  using M = Matrix<TestType>;
  Rng rng(9);
  for (const Activation act : {Activation::kRelu, Activation::kTanh}) {
    // 64 wide: the float kernel's 64-row tile; 5 inputs, of which rows 3, 4 are wanted.
    Mlp<TestType> net({5, 64, 64, 1}, act);
    net.init(Init::kDefault, rng);
    const Eigen::Index B = 37;
    const M x = random_matrix(5, B, rng).template cast<TestType>();
    const M dy = random_matrix(1, B, rng).template cast<TestType>();
    typename Mlp<TestType>::Tape tape;
    net.forward_train(x, tape);
    const M full = net.backward_input(tape, dy);
    std::vector<Eigen::Index> odd, rest;
    for (Eigen::Index b = 0; b < B; ++b) (b % 3 == 1 ? odd : rest).push_back(b);
    M dy_odd(1, static_cast<Eigen::Index>(odd.size()));
    for (std::size_t k = 0; k < odd.size(); ++k)
      dy_odd(0, static_cast<Eigen::Index>(k)) = dy(0, odd[k]);
    M dst = M::Zero(2, B);
    net.add_input_gradient(tape, odd, dy_odd, 3, dst);
    // float: core/nn/gemm, whose columns do not depend on the batch, so the bits are equal;
    // double (no learner trains one) uses Eigen's product, which blocks by shape.
    const double tol = std::is_same_v<TestType, float> ? 0.0 : 1e-14;
    for (Eigen::Index b = 0; b < B; ++b) {
      CAPTURE(b);
      const bool chosen = b % 3 == 1;
      for (Eigen::Index r = 0; r < 2; ++r)
        CHECK(std::abs(double(dst(r, b)) - (chosen ? double(full(3 + r, b)) : 0.0)) <= tol);
    }
    // It adds: a second call with the other samples completes the batch, and the tape is
    // left as forward_train() wrote it (backward_input gives the same bits again).
    M dy_rest(1, static_cast<Eigen::Index>(rest.size()));
    for (std::size_t k = 0; k < rest.size(); ++k)
      dy_rest(0, static_cast<Eigen::Index>(k)) = dy(0, rest[k]);
    net.add_input_gradient(tape, rest, dy_rest, 3, dst);
    CHECK((dst - full.bottomRows(2)).cwiseAbs().maxCoeff() <= tol);
    CHECK(net.backward_input(tape, dy) == full);
    const M before = dst;
    net.add_input_gradient(tape, {}, M::Zero(1, 0), 3, dst);  // no samples: nothing changes
    CHECK(dst == before);
    CHECK_THROWS_WITH(net.add_input_gradient(tape, {B}, M::Zero(1, 1), 3, dst),
                      Catch::Contains("outside the taped batch"));
    CHECK_THROWS_WITH(net.add_input_gradient(tape, {0}, M::Zero(1, 1), 2, dst),
                      Catch::Contains("dst is 2 x 37"));
  }
}

TEST_CASE("buffers keep their storage at a fixed batch size", "[unit][nn]") {
  Rng rng(7);
  Mlp<float> net({7, 16, 16, 1});
  net.init(Init::kDefault, rng);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(7, 8);
  const Eigen::MatrixXf dy = Eigen::MatrixXf::Ones(1, 8);
  Mlp<float>::Workspace ws;
  Mlp<float>::Tape tape;
  net.forward(x, ws);
  net.forward_train(x, tape);
  net.backward(tape, dy);
  std::vector<const float*> before;
  for (const auto& m : ws.out) before.push_back(m.data());
  for (const auto& m : tape.out) before.push_back(m.data());
  for (const auto& m : tape.delta) before.push_back(m.data());
  before.push_back(tape.dinput.data());
  before.push_back(tape.input.data());
  net.forward(x, ws);
  net.forward_train(x, tape);
  net.backward(tape, dy);
  std::vector<const float*> after;
  for (const auto& m : ws.out) after.push_back(m.data());
  for (const auto& m : tape.out) after.push_back(m.data());
  for (const auto& m : tape.delta) after.push_back(m.data());
  after.push_back(tape.dinput.data());
  after.push_back(tape.input.data());
  CHECK(before == after);
  // Inference between a training forward and its backward leaves the tape intact.
  Mlp<float>::Tape tape2;
  net.forward_train(x, tape2);
  net.forward(Eigen::MatrixXf::Random(7, 3), ws);
  net.zero_grad();
  net.backward(tape2, dy);
  const Eigen::VectorXf g_interleaved = net.grad();
  net.zero_grad();
  net.backward(tape, dy);
  CHECK(net.grad() == g_interleaved);
}

TEST_CASE("shape errors throw std::invalid_argument naming the sizes", "[unit][nn]") {
  CHECK_THROWS_AS(Mlp<float>({3}), std::invalid_argument);
  CHECK_THROWS_WITH(Mlp<float>({3, 0, 1}), Catch::Contains("is 0"));
  Mlp<double> net({3, 4, 2});
  Mlp<double>::Workspace ws;
  Mlp<double>::Tape tape;
  CHECK_THROWS_WITH(net.forward(Md::Zero(5, 2), ws),
                    Catch::Contains("5 x 2") && Catch::Contains("expects 3"));
  CHECK_THROWS_AS(net.forward_train(Md::Zero(2, 1), tape), std::invalid_argument);
  CHECK_THROWS_WITH(net.backward(tape, Md::Zero(2, 1)), Catch::Contains("no forward_train"));
  net.forward_train(Md::Zero(3, 4), tape);
  CHECK_THROWS_WITH(net.backward(tape, Md::Zero(2, 3)),
                    Catch::Contains("2 x 3") && Catch::Contains("2 x 4"));
  Vd small(3);
  CHECK_THROWS_WITH(net.backward(tape, Md::Zero(2, 4), small), Catch::Contains("3 entries"));
  CHECK_THROWS_WITH(net.set_params(Vd::Zero(7)), Catch::Contains("7 values"));
  Mlp<double> other({3, 5, 2});
  CHECK_THROWS_AS(other.backward(tape, Md::Zero(2, 4)), std::invalid_argument);
  CHECK_THROWS_AS(polyak_update(other, net, 0.5), std::invalid_argument);
  Rng rng(0);
  CHECK_THROWS_AS(net.init_layer(2, Init::kZero, rng), std::invalid_argument);
  Adam<double> adam(3, {});
  Vd p = Vd::Zero(4);
  CHECK_THROWS_WITH(adam.step(p, Vd::Zero(4)), Catch::Contains("holds 3"));
}

TEST_CASE("initialiser statistics follow the Keras and PyTorch definitions", "[unit][nn]") {
  const double fan_in = 400, fan_out = 300;
  Md w(300, 400);
  Vd b(300);
  const auto stats = [&](Init init, std::uint64_t seed) {
    Rng rng(seed);
    b.setConstant(7);  // must be overwritten
    init_dense<double>(init, w, b, rng);
    const double mean = w.mean();
    const double sd = std::sqrt((w.array() - mean).square().mean());
    return std::pair{mean, sd};
  };
  // Sampling error of a std over 120000 draws is about 0.2 %; allow 2 %.
  const auto check_uniform = [&](Init init, double limit) {
    INFO(to_string(init));
    const auto [mean, sd] = stats(init, 11);
    CHECK(std::abs(mean) < 0.01 * limit);
    CHECK(sd == Approx(limit / std::sqrt(3.0)).epsilon(0.02));
    CHECK(w.maxCoeff() <= limit);
    CHECK(w.minCoeff() >= -limit);
    CHECK(w.maxCoeff() > 0.99 * limit);
    CHECK(w.minCoeff() < -0.99 * limit);
  };
  const auto check_truncated = [&](Init init, double target_std) {
    INFO(to_string(init));
    const auto [mean, sd] = stats(init, 12);
    CHECK(std::abs(mean) < 0.01 * target_std);
    CHECK(sd == Approx(target_std).epsilon(0.02));
    // Truncation at 2 stddev of the underlying (scaled-up) normal.
    const double bound = 2 * target_std / kTruncatedNormalStd;
    CHECK(w.cwiseAbs().maxCoeff() <= bound);
    CHECK(w.cwiseAbs().maxCoeff() > 0.99 * bound);
  };
  check_uniform(Init::kUniform, 0.05);
  CHECK(b.isZero());
  check_uniform(Init::kLecunUniform, std::sqrt(3 / fan_in));
  check_uniform(Init::kGlorotUniform, std::sqrt(6 / (fan_in + fan_out)));
  check_uniform(Init::kHeUniform, std::sqrt(6 / fan_in));
  CHECK(b.isZero());
  check_truncated(Init::kGlorotNormal, std::sqrt(2 / (fan_in + fan_out)));
  check_truncated(Init::kHeNormal, std::sqrt(2 / fan_in));
  CHECK(b.isZero());
  {
    const auto [mean, sd] = stats(Init::kNormal, 13);
    CHECK(std::abs(mean) < 0.001);
    CHECK(sd == Approx(0.05).epsilon(0.02));
    CHECK(w.cwiseAbs().maxCoeff() > 3 * 0.05);  // not truncated
  }
  stats(Init::kZero, 14);
  CHECK(w.isZero());
  CHECK(b.isZero());
  // PyTorch nn.Linear: weights and biases U(-1/sqrt(fan_in), 1/sqrt(fan_in)).
  check_uniform(Init::kDefault, 1 / std::sqrt(fan_in));
  CHECK(b.cwiseAbs().maxCoeff() <= 1 / std::sqrt(fan_in));
  CHECK(b.cwiseAbs().maxCoeff() > 0.9 / std::sqrt(fan_in));
  CHECK(std::abs(b.mean()) < 0.1 / std::sqrt(fan_in));

  // Same seed, same network; per-layer fan-in is used (the first layer's limit differs).
  Rng r1(5), r2(5);
  Mlp<float> a({7, 64, 1}), c({7, 64, 1});
  a.init(Init::kHeUniform, r1);
  c.init(Init::kHeUniform, r2);
  CHECK(a.params() == c.params());
  CHECK(a.weight(0).cwiseAbs().maxCoeff() <= std::sqrt(6.0f / 7));
  CHECK(a.weight(0).cwiseAbs().maxCoeff() > std::sqrt(6.0f / 64));
  CHECK(a.weight(1).cwiseAbs().maxCoeff() <= std::sqrt(6.0f / 64));
  CHECK(init_from_name("glorot_normal") == Init::kGlorotNormal);
  CHECK_THROWS_WITH(init_from_name("xavier"), Catch::Contains("he_uniform"));
}

TEST_CASE("Adam's first steps follow the PyTorch update rule", "[unit][nn]") {
  // Reference values computed by hand (in double) from torch.optim.Adam's documented rule,
  // lr 0.1, betas (0.9, 0.999), eps 1e-8.
  Adam<double> adam(3, {.lr = 0.1});
  Vd p(3);
  p << 0.5, -1.0, 2.0;
  const double grads[3][3] = {{0.2, -0.4, 1.0}, {-0.1, 0.3, 0.5}, {0.0, 0.3, -2.0}};
  const double expected[3][3] = {{0.40000000499999977, -0.9000000024999999, 1.900000001},
                                 {0.37336630271867577, -0.89106750201213569, 1.806782038298161},
                                 {0.3527783739555212, -0.91803444384965038, 1.8274177408620567}};
  for (int t = 0; t < 3; ++t) {
    const Vd g = Eigen::Map<const Vd>(grads[t], 3);
    adam.step(p, g);
    for (int i = 0; i < 3; ++i) CHECK(p(i) == Approx(expected[t][i]).epsilon(1e-13));
  }
  CHECK(adam.state().step == 3);
  CHECK(adam.state().m(2) == Approx(-0.073999999999999982).epsilon(1e-13));
  CHECK(adam.state().v(1) == Approx(0.0003395901600000003).epsilon(1e-13));

  // A restored state continues exactly where the original would have gone.
  Adam<double> restored(3, {.lr = 0.1});
  restored.set_state(adam.state());
  Vd p2 = p;
  const Vd g4 = Vd::Constant(3, 0.7);
  adam.step(p, g4);
  restored.step(p2, g4);
  CHECK(p == p2);
  CHECK_THROWS_AS(restored.set_state(AdamState<double>{Vd::Zero(2), Vd::Zero(2), 0}),
                  std::invalid_argument);
}

TEST_CASE("SGD with and without momentum", "[unit][nn]") {
  Vd p = Vd::Constant(2, 1.0);
  const Vd g = (Vd(2) << 1.0, -2.0).finished();
  Sgd<double> plain(2, {.lr = 0.1});
  plain.step(p, g);
  CHECK(p(0) == Approx(0.9));
  CHECK(p(1) == Approx(1.2));
  // torch: buf_1 = g, buf_2 = 0.9 g + g = 1.9 g.
  Sgd<double> mom(2, {.lr = 0.1, .momentum = 0.9});
  p.setConstant(1.0);
  mom.step(p, g);
  mom.step(p, g);
  CHECK(p(0) == Approx(1.0 - 0.1 * (1.0 + 1.9)));
  CHECK(p(1) == Approx(1.0 + 0.2 * (1.0 + 1.9)));
}

TEST_CASE("clip_grad_norm returns the pre-clip norm and rescales like PyTorch", "[unit][nn]") {
  Vd g(2);
  g << 3.0, 4.0;
  CHECK(clip_grad_norm(g, 10.0) == Approx(5.0));
  CHECK(g(0) == 3.0);  // under the limit: untouched
  CHECK(clip_grad_norm(g, 1.0) == Approx(5.0));
  CHECK(g.norm() == Approx(5.0 / (5.0 + 1e-6)));  // max_norm / (norm + 1e-6)
  CHECK(g(1) / g(0) == Approx(4.0 / 3.0));
  // Jointly over two vectors: norm sqrt(9 + 16 + 144) = 13.
  Eigen::VectorXf a(2), b(1);
  a << 3, 4;
  b << 12;
  CHECK(clip_grad_norm({&a, &b}, 6.5f) == Approx(13.0f));
  CHECK(std::sqrt(a.squaredNorm() + b.squaredNorm()) == Approx(6.5f).epsilon(1e-5));
  CHECK(b(0) == Approx(6.0f).epsilon(1e-5));
  CHECK_THROWS_AS(clip_grad_norm(g, 0.0), std::invalid_argument);
}

TEST_CASE("Polyak update blends target towards source", "[unit][nn]") {
  Rng rng(8);
  Mlp<float> source({3, 8, 1}), target({3, 8, 1});
  source.init(Init::kDefault, rng);
  target.init(Init::kDefault, rng);
  const Eigen::VectorXf t0 = target.params();
  polyak_update(target, source, 0.005);
  const Eigen::VectorXf expected = 0.995f * t0 + 0.005f * source.params();
  CHECK((target.params() - expected).cwiseAbs().maxCoeff() < 1e-7f);
  polyak_update(target, source, 1.0);
  CHECK(target.params() == source.params());
  CHECK_THROWS_AS(polyak_update(target, source, 1.5), std::invalid_argument);
}

TEST_CASE("a 1-32-32-1 tanh net fits sin(x) with Adam", "[learning][nn]") {
  constexpr double kPi = 3.14159265358979323846;
  Rng rng(2024);
  Mlp<float> net({1, 32, 32, 1}, Activation::kTanh);
  net.init(Init::kDefault, rng);
  Eigen::MatrixXf x(1, 64), y(1, 64);
  for (int i = 0; i < 64; ++i) {
    x(0, i) = static_cast<float>(-kPi + 2 * kPi * i / 63.0);
    y(0, i) = std::sin(x(0, i));
  }
  Adam<float> adam(net.num_params(), {.lr = 3e-3});
  Mlp<float>::Tape tape;
  Eigen::MatrixXf dloss;
  float first = 0, last = 0;
  for (int step = 0; step < 2000; ++step) {
    net.zero_grad();
    const float loss = mse_loss(net.forward_train(x, tape), y, dloss);
    if (step == 0) first = loss;
    last = loss;
    net.backward(tape, dloss);
    adam.step(net.params(), net.grad());
  }
  INFO("initial MSE " << first << ", final MSE " << last);
  CHECK(last < 1e-3f);
  Mlp<float>::Workspace ws;
  Eigen::MatrixXf dummy;
  CHECK(mse_loss(net.forward(x, ws), y, dummy) < 1e-3f);
}
