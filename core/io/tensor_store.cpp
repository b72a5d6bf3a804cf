#include "core/io/tensor_store.hpp"

#include <cstring>

namespace rlx {
namespace {

template <class T>
Tensor make_tensor(Tensor::DType dt, const T* data, std::vector<std::int64_t> shape) {
  Tensor t;
  t.dtype = dt;
  t.shape = std::move(shape);
  const std::size_t n = element_count(t.shape);
  t.bytes.resize(n * sizeof(T));
  if (n) std::memcpy(t.bytes.data(), data, n * sizeof(T));  // x86-64 is little-endian
  return t;
}

template <class T>
void read_tensor(const TensorStore& s, const std::string& name, Tensor::DType dt, T* out,
                 std::size_t count) {
  const Tensor& t = s.at(name);
  if (t.dtype != dt)
    throw std::runtime_error("checkpoint tensor '" + name + "' has dtype " + dtype_name(t.dtype) +
                             ", expected " + dtype_name(dt));
  if (t.bytes.size() != count * sizeof(T))
    throw std::runtime_error("checkpoint tensor '" + name + "' has " +
                             std::to_string(t.bytes.size() / sizeof(T)) + " elements, expected " +
                             std::to_string(count) +
                             " (a checkpoint of a different scenario or network?)");
  if (count) std::memcpy(out, t.bytes.data(), count * sizeof(T));
}

}  // namespace

std::size_t element_count(const std::vector<std::int64_t>& shape) {
  std::size_t n = 1;
  for (auto d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

const char* dtype_name(Tensor::DType d) {
  switch (d) {
    case Tensor::DType::F32:
      return "F32";
    case Tensor::DType::F64:
      return "F64";
    case Tensor::DType::I64:
      return "I64";
    case Tensor::DType::U8:
      return "U8";
  }
  return "?";
}

void TensorStore::put_f32(const std::string& name, const float* data,
                          std::vector<std::int64_t> shape) {
  tensors_[name] = make_tensor(Tensor::DType::F32, data, std::move(shape));
}
void TensorStore::put_f64(const std::string& name, const double* data,
                          std::vector<std::int64_t> shape) {
  tensors_[name] = make_tensor(Tensor::DType::F64, data, std::move(shape));
}
void TensorStore::put_i64(const std::string& name, const std::int64_t* data,
                          std::vector<std::int64_t> shape) {
  tensors_[name] = make_tensor(Tensor::DType::I64, data, std::move(shape));
}
void TensorStore::put_vector(const std::string& name, const std::vector<float>& v) {
  put_f32(name, v.data(), {static_cast<std::int64_t>(v.size())});
}
void TensorStore::put_vector(const std::string& name, const std::vector<double>& v) {
  put_f64(name, v.data(), {static_cast<std::int64_t>(v.size())});
}

const Tensor& TensorStore::at(const std::string& name) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) throw std::runtime_error("checkpoint has no tensor '" + name + "'");
  return it->second;
}

void TensorStore::get_f32(const std::string& name, float* out, std::size_t count) const {
  read_tensor(*this, name, Tensor::DType::F32, out, count);
}
void TensorStore::get_f64(const std::string& name, double* out, std::size_t count) const {
  read_tensor(*this, name, Tensor::DType::F64, out, count);
}
void TensorStore::get_i64(const std::string& name, std::int64_t* out, std::size_t count) const {
  read_tensor(*this, name, Tensor::DType::I64, out, count);
}
std::vector<float> TensorStore::get_vector_f32(const std::string& name) const {
  std::vector<float> v(at(name).bytes.size() / sizeof(float));
  get_f32(name, v.data(), v.size());
  return v;
}
std::vector<double> TensorStore::get_vector_f64(const std::string& name) const {
  std::vector<double> v(at(name).bytes.size() / sizeof(double));
  get_f64(name, v.data(), v.size());
  return v;
}
double TensorStore::get_scalar(const std::string& name) const {
  double v;
  get_f64(name, &v, 1);
  return v;
}
std::int64_t TensorStore::get_int(const std::string& name) const {
  std::int64_t v;
  get_i64(name, &v, 1);
  return v;
}

}  // namespace rlx
