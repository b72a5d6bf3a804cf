#include "core/nn/mlp_store.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rlx {

void save_mlp(TensorStore& store, const std::string& name, const nn::Mlp<float>& net) {
  for (int l = 0; l < net.num_layers(); ++l) {
    const auto w = net.weight(l);
    // Row-major [out, in] is the column-major (in x out) transpose.
    const Eigen::MatrixXf wt = w.transpose();
    store.put_f32(fmt::format("{}.{}.weight", name, l), wt.data(), {w.rows(), w.cols()});
    store.put_f32(fmt::format("{}.{}.bias", name, l), net.bias(l).data(), {w.rows()});
  }
}

void load_mlp(const TensorStore& store, const std::string& name, nn::Mlp<float>& net) {
  for (int l = 0; l < net.num_layers(); ++l) {
    auto w = net.weight(l);
    Eigen::MatrixXf wt(w.cols(), w.rows());
    store.get_f32(fmt::format("{}.{}.weight", name, l), wt.data(),
                  static_cast<std::size_t>(wt.size()));
    const std::string wname = fmt::format("{}.{}.weight", name, l);
    const auto& shape = store.at(wname).shape;
    if (shape.size() != 2 || shape[0] != w.rows() || shape[1] != w.cols())
      throw std::runtime_error(
          fmt::format("checkpoint tensor '{}' has shape [{}], expected [{}, {}]", wname,
                      fmt::join(shape, ", "), w.rows(), w.cols()));
    w = wt.transpose();
    store.get_f32(fmt::format("{}.{}.bias", name, l), net.bias(l).data(),
                  static_cast<std::size_t>(w.rows()));
  }
}

// The visitors cannot see a TensorStore, so both directions go through the same layout:
// weights as [out, in] row-major, which is Eigen's column-major (in x out) transpose.
void visit_mlp(StateVisitor& v, const std::string& name, nn::Mlp<float>& net) {
  for (int l = 0; l < net.num_layers(); ++l) {
    auto w = net.weight(l);
    Eigen::MatrixXf wt = w.transpose();
    v.f32(fmt::format("{}.{}.weight", name, l), wt.data(), {w.rows(), w.cols()});
    if (v.loading()) w = wt.transpose();
    v.f32(fmt::format("{}.{}.bias", name, l), net.bias(l).data(), {w.rows()});
  }
}

void visit_adam(StateVisitor& v, const std::string& name, nn::Adam<float>& opt) {
  nn::AdamState<float> s = opt.state();
  v.f32(name + ".m", s.m.data(), {s.m.size()});
  v.f32(name + ".v", s.v.data(), {s.v.size()});
  v.value(name + ".step", s.step);
  if (v.loading()) opt.set_state(std::move(s));
}

}  // namespace rlx
