// Fuzz target: the safetensors reader (core/io/safetensors), what loading a checkpoint
// starts with. Bytes -> TensorStore; a store that parses is read through the typed getters
// and must survive a write/read round trip unchanged. Expected error: CheckpointError.
#include <vector>

#include "core/io/safetensors.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rlx::TensorStore store;
  try {
    store = rlx::parse_safetensors(rlx::fuzz::as_text(data, size), "fuzz.safetensors");
  } catch (const rlx::CheckpointError&) {
    return 0;
  }
  volatile double sink = 0;
  for (const auto& [name, t] : store.tensors()) {
    const std::size_t n = rlx::element_count(t.shape);
    if (t.dtype == rlx::Tensor::DType::F32) {
      std::vector<float> v(n);
      store.get_f32(name, v.data(), n);
      if (n) sink = sink + v[n - 1];
    } else if (t.dtype == rlx::Tensor::DType::F64) {
      std::vector<double> v(n);
      store.get_f64(name, v.data(), n);
      if (n) sink = sink + v[n - 1];
    } else if (t.dtype == rlx::Tensor::DType::I64) {
      std::vector<std::int64_t> v(n);
      store.get_i64(name, v.data(), n);
      if (n) sink = sink + static_cast<double>(v[n - 1]);
    }
  }
  // What parses must write and read back to the same store.
  const rlx::TensorStore again =
      rlx::parse_safetensors(rlx::serialize_safetensors(store), "round trip");
  if (again.metadata() != store.metadata() || again.tensors().size() != store.tensors().size())
    __builtin_trap();
  for (const auto& [name, t] : store.tensors()) {
    const rlx::Tensor& u = again.at(name);
    if (u.dtype != t.dtype || u.shape != t.shape || u.bytes != t.bytes) __builtin_trap();
  }
  return 0;
}
