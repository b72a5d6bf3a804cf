#pragma once
// Networks in checkpoints: per layer in PyTorch's nn.Linear layout (`<name>.<l>.weight` as
// [out, in] row-major, `<name>.<l>.bias`), so Python loads them straight into torch.
#include <string>

#include "core/io/tensor_store.hpp"
#include "core/nn/mlp.hpp"

namespace rlx {

void save_mlp(TensorStore& store, const std::string& name, const nn::Mlp<float>& net);
// Throws std::runtime_error naming the tensor on a missing tensor or a shape mismatch.
void load_mlp(const TensorStore& store, const std::string& name, nn::Mlp<float>& net);

}  // namespace rlx

#include "core/learn/state_visitor.hpp"
#include "core/nn/optim.hpp"

namespace rlx {

// The network's layers under the names save_mlp uses, saved or loaded (shape-checked).
void visit_mlp(StateVisitor& v, const std::string& name, nn::Mlp<float>& net);
// Adam's moments and step count as `<name>.m`, `<name>.v`, `<name>.step`.
void visit_adam(StateVisitor& v, const std::string& name, nn::Adam<float>& opt);

}  // namespace rlx
