#pragma once
// Named double slots that expressions bind to by address. Slots live in a deque so that
// adding a name never moves an existing one (muParser keeps raw pointers).
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlx {

class VarTable {
 public:
  // Adds a name and returns its slot index; throws if the name is taken.
  int add(const std::string& name, double value = 0.0) {
    if (find(name) >= 0) throw std::invalid_argument("variable '" + name + "' is defined twice");
    names_.push_back(name);
    values_.push_back(value);
    return static_cast<int>(names_.size()) - 1;
  }
  int find(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<int>(i);
    return -1;
  }
  double& operator[](int i) { return values_[static_cast<std::size_t>(i)]; }
  double operator[](int i) const { return values_[static_cast<std::size_t>(i)]; }
  double* address(int i) { return &values_[static_cast<std::size_t>(i)]; }
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }

 private:
  std::vector<std::string> names_;
  std::deque<double> values_;
};

}  // namespace rlx
