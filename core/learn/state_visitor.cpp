#include "core/learn/state_visitor.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Core>
#include <stdexcept>

namespace rlx {
namespace {

template <class Scalar>
void visit_matrix(StateVisitor& v, const std::string& name,
                  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& m) {
  using RowMajor = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor r = m;  // the checkpoint holds [rows, cols] in C order
  const std::vector<std::int64_t> shape = {m.rows(), m.cols()};
  if constexpr (std::is_same_v<Scalar, float>)
    v.f32(name, r.data(), shape);
  else
    v.f64(name, r.data(), shape);
  if (v.loading()) m = r;
}

// The stored tensor must have the visited shape, not only its element count.
void check_shape(const TensorStore& store, const std::string& name,
                 const std::vector<std::int64_t>& shape) {
  const auto& stored = store.at(name).shape;
  if (stored != shape)
    throw std::runtime_error(fmt::format(
        "checkpoint tensor '{}' has shape [{}], expected [{}] (a checkpoint of a different "
        "scenario or network?)",
        name, fmt::join(stored, ", "), fmt::join(shape, ", ")));
}

}  // namespace

void StateVisitor::matrix(const std::string& name, Eigen::MatrixXf& m) {
  visit_matrix(*this, name, m);
}
void StateVisitor::matrix(const std::string& name, Eigen::MatrixXd& m) {
  visit_matrix(*this, name, m);
}

void SaveVisitor::f32(const std::string& name, float* data, std::vector<std::int64_t> shape) {
  store_.put_f32(name, data, std::move(shape));
}
void SaveVisitor::f64(const std::string& name, double* data, std::vector<std::int64_t> shape) {
  store_.put_f64(name, data, std::move(shape));
}
void SaveVisitor::i64(const std::string& name, std::int64_t* data,
                      std::vector<std::int64_t> shape) {
  store_.put_i64(name, data, std::move(shape));
}
void SaveVisitor::vector(const std::string& name, std::vector<float>& v) {
  store_.put_vector(name, v);
}
void SaveVisitor::vector(const std::string& name, std::vector<double>& v) {
  store_.put_vector(name, v);
}

void LoadVisitor::f32(const std::string& name, float* data, std::vector<std::int64_t> shape) {
  check_shape(store_, name, shape);
  store_.get_f32(name, data, element_count(shape));
}
void LoadVisitor::f64(const std::string& name, double* data, std::vector<std::int64_t> shape) {
  check_shape(store_, name, shape);
  store_.get_f64(name, data, element_count(shape));
}
void LoadVisitor::i64(const std::string& name, std::int64_t* data,
                      std::vector<std::int64_t> shape) {
  check_shape(store_, name, shape);
  store_.get_i64(name, data, element_count(shape));
}
void LoadVisitor::vector(const std::string& name, std::vector<float>& v) {
  v = store_.get_vector_f32(name);
}
void LoadVisitor::vector(const std::string& name, std::vector<double>& v) {
  v = store_.get_vector_f64(name);
}

}  // namespace rlx
