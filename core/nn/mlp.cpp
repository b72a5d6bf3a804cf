#include "core/nn/mlp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/config_error.hpp"
#include "core/nn/gemm.hpp"
#include "core/nn/zero_rows.hpp"

namespace rlx::nn {
namespace {

std::string join_sizes(const std::vector<int>& sizes) {
  std::string s;
  for (const int n : sizes) {
    if (!s.empty()) s += "-";
    s += std::to_string(n);
  }
  return s;
}

// out = W in + b (bias broadcast over the batch), then the activation in place.
// noalias(): the product writes straight into out without a temporary.
// float layers use core/nn/gemm (allocation-free, bias and ReLU in the same pass); double
// ones, which no learner trains, keep Eigen's product.
template <typename Scalar>
void dense_forward(const Eigen::Map<const Matrix<Scalar>>& w,
                   const Eigen::Map<const Vector<Scalar>>& b, const ConstMatrixRef<Scalar>& in,
                   Activation act, Matrix<Scalar>& out) {
  out.resize(w.rows(), in.cols());  // no-op (no allocation) when the shape is unchanged
  if constexpr (std::is_same_v<Scalar, float>) {
    const bool relu = act == Activation::kRelu;
    gemm({.m = w.rows(),
          .n = in.cols(),
          .k = w.cols(),
          .a = w.data(),
          .lda = w.rows(),
          .b = in.data(),
          .bsp = 1,
          .bsj = in.outerStride(),
          .c = out.data(),
          .ldc = out.rows(),
          .bias = b.data()},
         relu ? GemmOut::kBiasRelu : GemmOut::kBias);
    if (!relu) apply_activation<Scalar>(act, out);
    return;
  }
  if (in.cols() == 1) {
    out.col(0).noalias() = w * in.col(0);
  } else {
    out.noalias() = w * in;
  }
  out.colwise() += b;
  apply_activation<Scalar>(act, out);
}

// Backward skips the zero rows of a layer's delta (units inactive over the whole batch) when
// that pays and keeps the bits (core/nn/zero_rows.hpp): a layer of at least 128 x 128 (at
// 64 x 64 the scans cost what the skipped rows save: the anchor's SAC and TD3 runs took the
// same CPU time with and without, bench_learners' 64-64 updates 3-5 % longer), at least 1/16
// of the rows zero, `in` finite when dL/dW is formed (in != nullptr) and the
// skipped rows of W finite when dL/din is. The kept rows go to packed_delta (live x n,
// leading dimension live); returns live, or -1 when the products run on the full delta.
// The buffers (packed_grad for dL/dW, when in != nullptr) are sized for every row of the
// taped batch on the first call, whether or not it packs: how many rows are kept, and whether
// a layer packs at all, vary from call to call, and buffers grown on demand would allocate
// long after warm-up.
std::int64_t pack_delta_rows(const float* delta, std::int64_t rows, std::int64_t n, std::int64_t ld,
                             std::int64_t batch, const float* w, std::int64_t cols, const float* in,
                             bool dinput, std::vector<std::uint16_t>& mask,
                             std::vector<float>& packed_delta, std::vector<float>& packed_grad) {
  constexpr std::int64_t kMinDim = 128, kMinSkippedShare = 16;
  if (rows < kMinDim || cols < kMinDim || n < 1) return -1;
  const auto words = static_cast<std::size_t>(row_mask_words(rows));
  if (mask.size() < words) mask.resize(words);
  if (packed_delta.size() < static_cast<std::size_t>(rows * batch))
    packed_delta.resize(static_cast<std::size_t>(rows * batch));
  if (in != nullptr && packed_grad.size() < static_cast<std::size_t>(rows * cols))
    packed_grad.resize(static_cast<std::size_t>(rows * cols));
  const std::int64_t live = nonzero_rows(delta, rows, n, ld, mask.data());
  if ((rows - live) * kMinSkippedShare < rows) return -1;
  if (in != nullptr && !all_finite(in, cols, n, cols)) return -1;  // in: cols x n, packed
  if (dinput && !all_finite(w, rows, cols, rows, mask.data())) return -1;
  pack_rows(delta, rows, n, ld, mask.data(), packed_delta.data());
  return live;
}

// The most weights and biases one network may have: 2.5e7 floats are 100 MB, and a learner
// keeps several copies (gradients, Adam moments, target networks), so a learner at the limit
// needs a few GB. The largest default network (td3, [400, 300]) has about 1.2e5.
constexpr double kMaxMlpParameters = 2.5e7;

}  // namespace

template <typename Scalar>
Mlp<Scalar>::Mlp(std::vector<int> sizes, Activation hidden, Activation output)
    : sizes_(std::move(sizes)), hidden_(hidden), output_(output) {
  if (sizes_.size() < 2)
    throw std::invalid_argument("Mlp: need at least {in, out} layer sizes, got " +
                                std::to_string(sizes_.size()) + " entries");
  for (std::size_t i = 0; i < sizes_.size(); ++i)
    if (sizes_[i] <= 0)
      throw std::invalid_argument("Mlp: layer size " + std::to_string(i) + " is " +
                                  std::to_string(sizes_[i]) + " in " + join_sizes(sizes_) +
                                  "; sizes must be positive");
  // Counted in double so that [200000, 200000] cannot overflow before it is refused.
  double weights = 0;
  for (std::size_t i = 0; i + 1 < sizes_.size(); ++i)
    weights += (static_cast<double>(sizes_[i]) + 1) * sizes_[i + 1];
  if (weights > kMaxMlpParameters)
    throw ConfigError("learner.hidden",
                      fmt::format("a network of layer sizes {} has {:.3g} parameters; at most "
                                  "{:.3g} (docs/scenario-format.md, size limits): choose "
                                  "narrower or fewer hidden layers",
                                  join_sizes(sizes_), weights, kMaxMlpParameters));
  Eigen::Index n = 0;
  for (int l = 0; l < num_layers(); ++l) {
    offsets_.push_back(n);
    n += rows(l) * cols(l) + rows(l);
  }
  params_ = Vec::Zero(n);
  grad_ = Vec::Zero(n);
}

template <typename Scalar>
std::string Mlp<Scalar>::describe() const {
  return join_sizes(sizes_) + " " + to_string(hidden_) + "/" + to_string(output_);
}

template <typename Scalar>
void Mlp<Scalar>::set_params(const ConstVectorRef<Scalar>& p) {
  if (p.size() != params_.size())
    throw std::invalid_argument("Mlp::set_params: got " + std::to_string(p.size()) + " values, " +
                                describe() + " has " + std::to_string(params_.size()) +
                                " parameters");
  params_ = p;
}

template <typename Scalar>
void Mlp<Scalar>::check_layer(const char* where, int l) const {
  if (l < 0 || l >= num_layers())
    throw std::invalid_argument(std::string(where) + ": layer " + std::to_string(l) +
                                " out of range; " + describe() + " has " +
                                std::to_string(num_layers()) + " layers");
}

template <typename Scalar>
void Mlp<Scalar>::init(Init init, Rng& rng) {
  for (int l = 0; l < num_layers(); ++l) init_layer(l, init, rng);
}

template <typename Scalar>
void Mlp<Scalar>::init_layer(int l, Init init, Rng& rng) {
  check_layer("Mlp::init_layer", l);
  init_dense<Scalar>(init, weight(l), bias(l), rng);
}

template <typename Scalar>
void Mlp<Scalar>::check_input(const char* where, const ConstMatrixRef<Scalar>& x) const {
  if (sizes_.empty()) throw std::invalid_argument(std::string(where) + ": empty network");
  if (x.rows() != in_dim() || x.cols() < 1)
    throw std::invalid_argument(std::string(where) + ": input is " + std::to_string(x.rows()) +
                                " x " + std::to_string(x.cols()) + ", " + describe() + " expects " +
                                std::to_string(in_dim()) +
                                " x batch (features x batch, batch >= 1)");
}

template <typename Scalar>
auto Mlp<Scalar>::forward(const ConstMatrixRef<Scalar>& x, Workspace& ws) const -> const Mat& {
  check_input("Mlp::forward", x);
  const auto L = static_cast<std::size_t>(num_layers());
  if (ws.out.size() != L) ws.out.resize(L);
  for (int l = 0; l < num_layers(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    dense_forward<Scalar>(weight(l), bias(l), l == 0 ? x : ConstMatrixRef<Scalar>(ws.out[i - 1]),
                          activation(l), ws.out[i]);
  }
  return ws.out.back();
}

template <typename Scalar>
auto Mlp<Scalar>::forward_train(const ConstMatrixRef<Scalar>& x, Tape& tape) const -> const Mat& {
  check_input("Mlp::forward_train", x);
  const auto L = static_cast<std::size_t>(num_layers());
  if (tape.out.size() != L) tape.out.resize(L);
  if (tape.delta.size() != L) tape.delta.resize(L);
  if (tape.wt.size() != L) tape.wt.resize(L);
  tape.input = x;  // kept for dL/dW1; same shape on the next call, so no allocation
  for (int l = 0; l < num_layers(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    dense_forward<Scalar>(
        weight(l), bias(l),
        l == 0 ? ConstMatrixRef<Scalar>(tape.input) : ConstMatrixRef<Scalar>(tape.out[i - 1]),
        activation(l), tape.out[i]);
  }
  tape.batch = x.cols();
  return tape.out.back();
}

template <typename Scalar>
auto Mlp<Scalar>::backward(Tape& tape, const ConstMatrixRef<Scalar>& dout,
                           VectorRef<Scalar> grad) const -> const Mat& {
  if (grad.size() != params_.size())
    throw std::invalid_argument("Mlp::backward: gradient vector has " +
                                std::to_string(grad.size()) + " entries, " + describe() + " has " +
                                std::to_string(params_.size()) + " parameters");
  return backward_impl(tape, dout, grad.data(), true);
}

template <typename Scalar>
auto Mlp<Scalar>::backward_input(Tape& tape, const ConstMatrixRef<Scalar>& dout) const
    -> const Mat& {
  return backward_impl(tape, dout, nullptr, true);
}

template <typename Scalar>
void Mlp<Scalar>::check_tape(const char* where, const Tape& tape) const {
  const auto L = static_cast<std::size_t>(num_layers());
  if (tape.batch == 0 || tape.out.size() != L || tape.input.rows() != in_dim())
    throw std::invalid_argument(std::string(where) + ": the tape holds no forward_train() of " +
                                describe());
  for (std::size_t i = 0; i < L; ++i)
    if (tape.out[i].rows() != sizes_[i + 1] || tape.out[i].cols() != tape.batch)
      throw std::invalid_argument(std::string(where) +
                                  ": the tape was filled by another network, not " + describe());
}

// Reverse-mode through y_l = f_l(W_l y_{l-1} + b_l), with y_0 = x:
//   delta_l = dL/dy_l * f_l'      (elementwise, from the stored output y_l)
//   dL/dW_l += delta_l y_{l-1}^T,  dL/db_l += sum over the batch of delta_l
//   dL/dy_{l-1} = W_l^T delta_l
template <typename Scalar>
auto Mlp<Scalar>::backward_impl(Tape& tape, const ConstMatrixRef<Scalar>& dout, Scalar* grad,
                                bool want_dinput, bool store) const -> const Mat& {
  const auto L = static_cast<std::size_t>(num_layers());
  check_tape("Mlp::backward", tape);
  if (dout.rows() != out_dim() || dout.cols() != tape.batch)
    throw std::invalid_argument("Mlp::backward: dL/dout is " + std::to_string(dout.rows()) + " x " +
                                std::to_string(dout.cols()) + ", expected " +
                                std::to_string(out_dim()) + " x " + std::to_string(tape.batch) +
                                " (out x the batch of the last forward_train)");
  const bool batch1 = tape.batch == 1;
  tape.delta[L - 1] = dout;
  multiply_by_derivative<Scalar>(output_, tape.out[L - 1], tape.delta[L - 1]);
  for (int l = num_layers() - 1; l >= 0; --l) {
    const auto i = static_cast<std::size_t>(l);
    const Mat& delta = tape.delta[i];
    const Mat& in = l == 0 ? tape.input : tape.out[i - 1];
    Mat& dprev = l == 0 ? tape.dinput : tape.delta[i - 1];
    if constexpr (std::is_same_v<Scalar, float>) {
      const bool dinput = l > 0 || want_dinput;
      const float* w = params_.data() + w_off(l);
      // live >= 0: the products below run on the nonzero rows of delta only, packed.
      const std::int64_t live =
          pack_delta_rows(delta.data(), rows(l), tape.batch, rows(l), tape.batch, w, cols(l),
                          grad != nullptr ? in.data() : nullptr, dinput, tape.live_rows,
                          tape.packed_delta, tape.packed_grad);
      if (grad != nullptr) {
        // dL/dW += delta in^T: sum over the batch, B(p = sample, j = input) = in(j, p)
        const auto out = store ? GemmOut::kStore : GemmOut::kAdd;  // kStore: 0 + s, as kAdd on 0
        if (live < 0) {
          gemm({.m = rows(l),
                .n = cols(l),
                .k = tape.batch,
                .a = delta.data(),
                .lda = rows(l),
                .b = in.data(),
                .bsp = cols(l),
                .bsj = 1,
                .c = grad + w_off(l),
                .ldc = rows(l)},
               out);
        } else {  // the kept rows' sums, then spread out with zero rows between them
          // Stored: 0 + s, as the full product stores. Added: the raw sum s, formed as
          // -0 + s (-0 is the exact identity of addition, where +0 turns an s of -0 into +0),
          // so that the spread gives C + s as the full product does.
          if (!store) std::fill_n(tape.packed_grad.data(), live * cols(l), -0.0f);
          gemm({.m = live,
                .n = cols(l),
                .k = tape.batch,
                .a = tape.packed_delta.data(),
                .lda = live,
                .b = in.data(),
                .bsp = cols(l),
                .bsj = 1,
                .c = tape.packed_grad.data(),
                .ldc = live},
               store ? GemmOut::kStore : GemmOut::kAdd);
          unpack_rows(tape.packed_grad.data(), rows(l), cols(l), tape.live_rows.data(),
                      grad + w_off(l), rows(l), !store);
        }
        Eigen::Map<Vec> db(grad + b_off(l), rows(l));
        if (store) db.setZero();
        db += delta.rowwise().sum();
      }
      if (!dinput) break;
      dprev.resize(cols(l), tape.batch);
      // dL/dy_{l-1} = W^T delta, with W^T copied so that the kernel reads it by columns; a
      // ReLU below is applied in the same pass (zero where its output was not positive).
      Mat& wt = tape.wt[i];
      wt.resize(cols(l), rows(l));  // same shape every call: no allocation
      transpose(w, rows(l), cols(l), rows(l), wt.data(), cols(l));
      if (live >= 0) keep_columns(wt.data(), cols(l), rows(l), cols(l), tape.live_rows.data());
      const bool gate = l > 0 && hidden_ == Activation::kRelu;
      gemm({.m = cols(l),
            .n = tape.batch,
            .k = live < 0 ? rows(l) : live,
            .a = wt.data(),
            .lda = cols(l),
            .b = live < 0 ? delta.data() : tape.packed_delta.data(),
            .bsp = 1,
            .bsj = live < 0 ? rows(l) : live,
            .c = dprev.data(),
            .ldc = cols(l),
            .gate = gate ? tape.out[i - 1].data() : nullptr},
           gate ? GemmOut::kStoreReluGate : GemmOut::kStore);
      if (l > 0 && !gate) multiply_by_derivative<Scalar>(hidden_, tape.out[i - 1], dprev);
      continue;
    }
    if (grad != nullptr) {
      Eigen::Map<Mat> dw(grad + w_off(l), rows(l), cols(l));
      Eigen::Map<Vec> db(grad + b_off(l), rows(l));
      if (store) {
        dw.setZero();
        db.setZero();
      }
      // At batch 1 the product has depth 1: an outer product beats a depth-1 GEMM.
      if (batch1) {
        dw.noalias() += delta.col(0) * in.col(0).transpose();
        db += delta.col(0);
      } else {
        dw.noalias() += delta * in.transpose();
        db += delta.rowwise().sum();
      }
    }
    if (l == 0 && !want_dinput) break;
    dprev.resize(cols(l), tape.batch);
    if (batch1) {
      dprev.col(0).noalias() = weight(l).transpose() * delta.col(0);
    } else {
      dprev.noalias() = weight(l).transpose() * delta;
    }
    if (l > 0) multiply_by_derivative<Scalar>(hidden_, tape.out[i - 1], dprev);
  }
  return tape.dinput;
}

template <typename Scalar>
void Mlp<Scalar>::backward_params(Tape& tape, const ConstMatrixRef<Scalar>& dout) {
  backward_impl(tape, dout, grad_.data(), false);
}

template <typename Scalar>
void Mlp<Scalar>::set_grad(Tape& tape, const ConstMatrixRef<Scalar>& dout) {
  backward_impl(tape, dout, grad_.data(), false, true);
}

// backward_input() restricted to `samples`: their layer outputs (the activation
// derivatives need them) are copied into tape.picked, and the deltas and dL/dx use the first
// n columns of the tape's batch-sized buffers, so nothing is allocated after the first call.
template <typename Scalar>
void Mlp<Scalar>::add_input_gradient(Tape& tape, const std::vector<Eigen::Index>& samples,
                                     const ConstMatrixRef<Scalar>& dout, Eigen::Index row0,
                                     MatrixRef<Scalar> dst) const {
  check_tape("Mlp::add_input_gradient", tape);
  const auto L = static_cast<std::size_t>(num_layers());
  const auto n = static_cast<Eigen::Index>(samples.size());
  const Eigen::Index cap = tape.batch;
  if (dout.rows() != out_dim() || dout.cols() != n || n > cap)
    throw std::invalid_argument(fmt::format(
        "Mlp::add_input_gradient: dL/dout is {} x {}, expected {} x {} (out x the samples, at "
        "most the taped batch of {})",
        dout.rows(), dout.cols(), out_dim(), n, cap));
  if (row0 < 0 || row0 >= in_dim() || dst.rows() != in_dim() - row0 || dst.cols() != cap)
    throw std::invalid_argument(fmt::format(
        "Mlp::add_input_gradient: dst is {} x {} for input rows from {}; expected {} x {}",
        dst.rows(), dst.cols(), row0, in_dim() - row0, cap));
  for (const Eigen::Index c : samples)
    if (c < 0 || c >= cap)
      throw std::invalid_argument(fmt::format(
          "Mlp::add_input_gradient: sample {} is outside the taped batch of {}", c, cap));
  if (n == 0) return;
  auto fit = [cap](Mat& m, Eigen::Index rows) {
    if (m.rows() != rows || m.cols() != cap) m.resize(rows, cap);
  };
  if (tape.picked.size() != L) tape.picked.resize(L);
  for (std::size_t i = 0; i < L; ++i) {
    Mat& p = tape.picked[i];
    fit(p, sizes_[i + 1]);
    fit(tape.delta[i], sizes_[i + 1]);
    if (i + 1 == L && output_ == Activation::kLinear) continue;  // its derivative reads nothing
    const Eigen::Index r = p.rows();
    for (Eigen::Index k = 0; k < n; ++k)
      std::copy_n(tape.out[i].data() + samples[static_cast<std::size_t>(k)] * r, r,
                  p.data() + k * r);
  }
  fit(tape.dinput, in_dim());
  tape.delta[L - 1].leftCols(n) = dout;
  multiply_by_derivative<Scalar>(output_, tape.picked[L - 1].leftCols(n),
                                 tape.delta[L - 1].leftCols(n));
  for (int l = num_layers() - 1; l >= 0; --l) {
    const auto i = static_cast<std::size_t>(l);
    const Eigen::Index r0 = l == 0 ? row0 : 0, m = cols(l) - r0;  // dL/dx rows wanted
    Mat& dprev = l == 0 ? tape.dinput : tape.delta[i - 1];
    const bool gate = l > 0 && hidden_ == Activation::kRelu;
    if constexpr (std::is_same_v<Scalar, float>) {
      const float* w = params_.data() + w_off(l);
      const std::int64_t live =
          pack_delta_rows(tape.delta[i].data(), rows(l), n, rows(l), cap, w, cols(l), nullptr, true,
                          tape.live_rows, tape.packed_delta, tape.packed_grad);
      Mat& wt = tape.wt[i];
      wt.resize(cols(l), rows(l));
      transpose(w, rows(l), cols(l), rows(l), wt.data(), cols(l));
      if (live >= 0) keep_columns(wt.data(), cols(l), rows(l), cols(l), tape.live_rows.data());
      gemm({.m = m,
            .n = n,
            .k = live < 0 ? rows(l) : live,
            .a = wt.data() + r0,
            .lda = cols(l),
            .b = live < 0 ? tape.delta[i].data() : tape.packed_delta.data(),
            .bsp = 1,
            .bsj = live < 0 ? rows(l) : live,
            .c = dprev.data(),
            .ldc = dprev.rows(),
            .gate = gate ? tape.picked[i - 1].data() : nullptr},
           gate ? GemmOut::kStoreReluGate : GemmOut::kStore);
      if (l > 0 && !gate)
        multiply_by_derivative<Scalar>(hidden_, tape.picked[i - 1].leftCols(n), dprev.leftCols(n));
    } else {
      dprev.topLeftCorner(m, n).noalias() =
          weight(l).rightCols(m).transpose() * tape.delta[i].leftCols(n);
      if (l > 0)
        multiply_by_derivative<Scalar>(hidden_, tape.picked[i - 1].leftCols(n), dprev.leftCols(n));
    }
  }
  for (Eigen::Index k = 0; k < n; ++k)
    dst.col(samples[static_cast<std::size_t>(k)]) += tape.dinput.col(k).head(in_dim() - row0);
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace rlx::nn
