#pragma once
// Named tensors plus string metadata: what a checkpoint holds. Learners write their
// weights, optimiser moments, buffers and counters here; core/io/safetensors.* reads and
// writes the store in the safetensors format so Python can load the weights.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlx {

struct Tensor {
  enum class DType { F32, F64, I64, U8 };
  DType dtype = DType::F32;
  std::vector<std::int64_t> shape;
  std::vector<std::uint8_t> bytes;  // little-endian, row-major (C order) as safetensors has it
};

// "F32", "F64", "I64", "U8": the safetensors spelling, also used in error messages.
const char* dtype_name(Tensor::DType d);

// The number of elements of a tensor of `shape` (1 for a scalar, shape {}).
std::size_t element_count(const std::vector<std::int64_t>& shape);

class TensorStore {
 public:
  // Writers: `data` holds the product of `shape` elements.
  void put_f32(const std::string& name, const float* data, std::vector<std::int64_t> shape);
  void put_f64(const std::string& name, const double* data, std::vector<std::int64_t> shape);
  void put_i64(const std::string& name, const std::int64_t* data, std::vector<std::int64_t> shape);
  void put_vector(const std::string& name, const std::vector<float>& v);
  void put_vector(const std::string& name, const std::vector<double>& v);
  void put_scalar(const std::string& name, double v) { put_f64(name, &v, {}); }
  void put_int(const std::string& name, std::int64_t v) { put_i64(name, &v, {}); }

  // Readers: throw std::runtime_error naming the tensor on a missing name, wrong dtype or
  // wrong element count (a checkpoint from another scenario, or a corrupt one).
  void get_f32(const std::string& name, float* out, std::size_t count) const;
  void get_f64(const std::string& name, double* out, std::size_t count) const;
  void get_i64(const std::string& name, std::int64_t* out, std::size_t count) const;
  std::vector<float> get_vector_f32(const std::string& name) const;
  std::vector<double> get_vector_f64(const std::string& name) const;
  double get_scalar(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  bool has(const std::string& name) const { return tensors_.count(name) > 0; }
  const Tensor& at(const std::string& name) const;

  std::map<std::string, Tensor>& tensors() { return tensors_; }
  const std::map<std::string, Tensor>& tensors() const { return tensors_; }
  std::map<std::string, std::string>& metadata() { return metadata_; }
  const std::map<std::string, std::string>& metadata() const { return metadata_; }

 private:
  std::map<std::string, Tensor> tensors_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace rlx
