#pragma once
// An error in a scenario value found after loading (e.g. an unknown variable inside a
// formula). `key` is the dotted path ("env.observe[2]") so the CLI can print the file,
// line and column the loader recorded for it.
#include <stdexcept>
#include <string>

namespace rlx {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace rlx
