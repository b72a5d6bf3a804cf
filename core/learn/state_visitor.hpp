#pragma once
// One list of what a learner saves, used by both save and load (as SB3's
// _get_torch_save_params): a learner's visit_state(StateVisitor&) names every tensor and
// counter once, and the visitor either copies it into a checkpoint or back out of one, so a
// tensor cannot be saved and forgotten on load.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/tensor_store.hpp"

namespace rlx {

class StateVisitor {
 public:
  virtual ~StateVisitor() = default;
  virtual bool loading() const = 0;

  // A fixed-size tensor at `data` with `shape` (row-major): written from it, or read into it
  // (a missing tensor, another dtype or another element count throws naming the tensor).
  virtual void f32(const std::string& name, float* data, std::vector<std::int64_t> shape) = 0;
  virtual void f64(const std::string& name, double* data, std::vector<std::int64_t> shape) = 0;
  virtual void i64(const std::string& name, std::int64_t* data,
                   std::vector<std::int64_t> shape) = 0;

  // Scalars and counters.
  void value(const std::string& name, double& v) { f64(name, &v, {}); }
  void value(const std::string& name, float& v) { f32(name, &v, {}); }
  void value(const std::string& name, std::int64_t& v) { i64(name, &v, {}); }  // also long
  void value(const std::string& name, int& v) {
    std::int64_t x = v;
    i64(name, &x, {});
    v = static_cast<int>(x);
  }
  void value(const std::string& name, bool& v) {
    std::int64_t x = v ? 1 : 0;
    i64(name, &x, {});
    v = x != 0;
  }
  // A matrix of fixed shape, stored row-major [rows, cols] whatever Eigen's layout (the
  // checkpoint layout of the existing format).
  void matrix(const std::string& name, Eigen::MatrixXf& m);
  void matrix(const std::string& name, Eigen::MatrixXd& m);
  // A vector whose length is whatever was saved (load resizes).
  virtual void vector(const std::string& name, std::vector<float>& v) = 0;
  virtual void vector(const std::string& name, std::vector<double>& v) = 0;
};

// Copies every visited item into `store`.
class SaveVisitor final : public StateVisitor {
 public:
  explicit SaveVisitor(TensorStore& store) : store_(store) {}
  bool loading() const override { return false; }
  void f32(const std::string& name, float* data, std::vector<std::int64_t> shape) override;
  void f64(const std::string& name, double* data, std::vector<std::int64_t> shape) override;
  void i64(const std::string& name, std::int64_t* data, std::vector<std::int64_t> shape) override;
  void vector(const std::string& name, std::vector<float>& v) override;
  void vector(const std::string& name, std::vector<double>& v) override;

 private:
  TensorStore& store_;
};

// Copies every visited item out of `store`; throws std::runtime_error naming the tensor.
class LoadVisitor final : public StateVisitor {
 public:
  explicit LoadVisitor(const TensorStore& store) : store_(store) {}
  bool loading() const override { return true; }
  void f32(const std::string& name, float* data, std::vector<std::int64_t> shape) override;
  void f64(const std::string& name, double* data, std::vector<std::int64_t> shape) override;
  void i64(const std::string& name, std::int64_t* data, std::vector<std::int64_t> shape) override;
  void vector(const std::string& name, std::vector<float>& v) override;
  void vector(const std::string& name, std::vector<double>& v) override;

 private:
  const TensorStore& store_;
};

}  // namespace rlx
