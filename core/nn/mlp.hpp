#pragma once
// A fully connected network y = f_out(W_L ... f(W_1 x + b_1) ... + b_L) as a value type.
// All parameters live in ONE contiguous vector laid out W1, b1, W2, b2, ... Each W is
// (out x in) like PyTorch's Linear.weight, but column-major where PyTorch is row-major, so
// moving weights to or from PyTorch means a transpose of each W. Optimisers, Polyak
// averaging, copying and checkpoints work on params() and grad(), which share that layout;
// weight(l) and bias(l) are Eigen::Map views made on demand, so copying an Mlp is a plain copy.
//
// Batches are column-major: x is (in x batch), so one sample is a column vector.
// x binds without a copy to any Matrix, Vector or column block of the same Scalar; an
// expression (say obs.cast<float>()) is evaluated into a temporary, i.e. allocates, so cast
// into a buffer of the learner's first.
// Two kinds of caller-owned buffers keep inference and training apart (a learner can act
// while it holds a training tape), and both are allocation-free after the first call at a
// given batch size:
//   Workspace: forward() only;
//   Tape: forward_train() keeps every layer's output for backward(), which accumulates
//         dL/dparams into a gradient vector and returns dL/dx (for DDPG/TD3/SAC actor
//         updates through a critic).
#include <cstdint>
#include <string>
#include <vector>

#include "core/nn/activation.hpp"
#include "core/nn/init.hpp"
#include "core/nn/types.hpp"
#include "core/random/rng.hpp"

namespace rlx::nn {

template <typename Scalar>
class Mlp {
 public:
  using Mat = Matrix<Scalar>;
  using Vec = Vector<Scalar>;

  // Inference buffers: one output matrix per layer.
  struct Workspace {
    std::vector<Mat> out;
  };

  // Training cache: the input and every layer's post-activation output, plus backward's
  // per-layer deltas and dL/dx. Filled by forward_train(), read by backward().
  struct Tape {
    Mat input;
    std::vector<Mat> out;
    std::vector<Mat> delta;
    std::vector<Mat> wt;      // W_l^T, backward's copy (float networks)
    std::vector<Mat> picked;  // add_input_gradient's copy of the outputs of its samples
    Mat dinput;
    // Zero rows of a delta skipped in backward (core/nn/zero_rows.hpp): which rows are kept,
    // those rows packed, and the packed dL/dW; grown to the largest layer, never shrunk.
    std::vector<std::uint16_t> live_rows;
    std::vector<Scalar> packed_delta, packed_grad;
    Eigen::Index batch = 0;  // 0 until forward_train() has run
  };

  Mlp() = default;
  // sizes = {in, h1, ..., out}, at least two entries, all positive. Parameters start at zero;
  // call init().
  explicit Mlp(std::vector<int> sizes, Activation hidden = Activation::kRelu,
               Activation output = Activation::kLinear);

  const std::vector<int>& sizes() const { return sizes_; }
  int in_dim() const { return sizes_.front(); }
  int out_dim() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  Eigen::Index num_params() const { return params_.size(); }
  Activation hidden_activation() const { return hidden_; }
  Activation output_activation() const { return output_; }
  // "7-128-128-1 relu/linear", for messages and logs.
  std::string describe() const;

  // Flat parameter and gradient vectors (same layout).
  Vec& params() { return params_; }
  const Vec& params() const { return params_; }
  Vec& grad() { return grad_; }
  const Vec& grad() const { return grad_; }
  void zero_grad() { grad_.setZero(); }
  // Copies a flat vector in (e.g. from a checkpoint); its size must be num_params().
  void set_params(const ConstVectorRef<Scalar>& p);

  // Views of layer l (0-based): weight (sizes[l+1] x sizes[l]) and bias (sizes[l+1]).
  Eigen::Map<Mat> weight(int l) { return {params_.data() + w_off(l), rows(l), cols(l)}; }
  Eigen::Map<const Mat> weight(int l) const {
    return {params_.data() + w_off(l), rows(l), cols(l)};
  }
  Eigen::Map<Vec> bias(int l) { return {params_.data() + b_off(l), rows(l)}; }
  Eigen::Map<const Vec> bias(int l) const { return {params_.data() + b_off(l), rows(l)}; }
  Eigen::Map<Mat> weight_grad(int l) { return {grad_.data() + w_off(l), rows(l), cols(l)}; }
  Eigen::Map<Vec> bias_grad(int l) { return {grad_.data() + b_off(l), rows(l)}; }

  // Initialises every layer with `init` (see init.hpp), layer by layer from the input side.
  void init(Init init, Rng& rng);
  // Re-initialises one layer, e.g. a small-uniform final layer for DDPG.
  void init_layer(int l, Init init, Rng& rng);

  // Inference. Returns a reference into ws, valid until ws is used again.
  const Mat& forward(const ConstMatrixRef<Scalar>& x, Workspace& ws) const;

  // Training forward pass; the tape keeps what backward() needs. Returns the output.
  const Mat& forward_train(const ConstMatrixRef<Scalar>& x, Tape& tape) const;
  // Back-propagates dL/dy (out x batch, the batch of the last forward_train) through the
  // tape: ADDS dL/dparams to grad (a vector of num_params() entries) and returns dL/dx
  // (in x batch, a reference into the tape). The tape's activations are left unchanged, so
  // backward may run again with another dL/dy.
  const Mat& backward(Tape& tape, const ConstMatrixRef<Scalar>& dout, VectorRef<Scalar> grad) const;
  // Same, accumulating into this network's own grad().
  const Mat& backward(Tape& tape, const ConstMatrixRef<Scalar>& dout) {
    return backward(tape, dout, grad_);
  }
  // Same without dL/dx (one product less), for a loss whose input gradient is not used.
  void backward_params(Tape& tape, const ConstMatrixRef<Scalar>& dout);
  // grad() = dL/dparams of this batch: zero_grad() then backward_params() in one pass (the
  // weight gradients are stored where they would be added to zeros), the same bits.
  void set_grad(Tape& tape, const ConstMatrixRef<Scalar>& dout);
  // dL/dx only; no parameter gradient is formed (an actor's loss through a frozen critic).
  const Mat& backward_input(Tape& tape, const ConstMatrixRef<Scalar>& dout) const;
  // dL/dx for some samples of the taped batch only: column k of dout (out x samples.size())
  // is dL/dy of sample samples[k], and rows [row0, in_dim) of that sample's dL/dx are ADDED to
  // column samples[k] of dst ((in_dim - row0) x batch). For a loss that reaches each sample
  // through one of several networks (SAC's min(Q1, Q2)): each network back-propagates only
  // the samples it won, not the whole batch with zeros for the others. In a float network a
  // sample's bits are those backward_input() gives it (core/nn/gemm's columns never depend
  // on the other columns); a double one agrees to rounding.
  void add_input_gradient(Tape& tape, const std::vector<Eigen::Index>& samples,
                          const ConstMatrixRef<Scalar>& dout, Eigen::Index row0,
                          MatrixRef<Scalar> dst) const;

 private:
  Eigen::Index rows(int l) const { return sizes_[static_cast<std::size_t>(l) + 1]; }
  Eigen::Index cols(int l) const { return sizes_[static_cast<std::size_t>(l)]; }
  Eigen::Index w_off(int l) const { return offsets_[static_cast<std::size_t>(l)]; }
  Eigen::Index b_off(int l) const { return w_off(l) + rows(l) * cols(l); }
  Activation activation(int l) const { return l + 1 == num_layers() ? output_ : hidden_; }
  void check_input(const char* where, const ConstMatrixRef<Scalar>& x) const;
  void check_layer(const char* where, int l) const;
  // store: grad is overwritten (set_grad) instead of added to.
  const Mat& backward_impl(Tape& tape, const ConstMatrixRef<Scalar>& dout, Scalar* grad,
                           bool want_dinput, bool store = false) const;
  void check_tape(const char* where, const Tape& tape) const;

  std::vector<int> sizes_;
  std::vector<Eigen::Index> offsets_;  // start of W_l in params_
  Activation hidden_ = Activation::kRelu;
  Activation output_ = Activation::kLinear;
  Vec params_;
  Vec grad_;
};

// True when a and b have the same sizes (hence the same parameter layout).
template <typename Scalar>
bool same_shape(const Mlp<Scalar>& a, const Mlp<Scalar>& b) {
  return a.sizes() == b.sizes();
}

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace rlx::nn
