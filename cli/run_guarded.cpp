#include "cli/run_guarded.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <new>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {

int run_guarded(const std::string& command, const std::function<int()>& body, int io_code) {
  try {
    return body();
  } catch (const ScenarioError& e) {
    spdlog::error("{}", e.what());
  } catch (const CheckpointError& e) {
    spdlog::error("{}", e.what());
  } catch (const ConfigError& e) {
    spdlog::error("{}: {}", e.key(), e.what());
  } catch (const std::bad_alloc&) {
    spdlog::error(
        "rlx {}: out of memory building what the input describes (a network, table or buffer "
        "size too large for this machine); reduce it",
        command);
  } catch (const IoError& e) {  // disk full, --out a file or under /proc: fix and rerun
    spdlog::error("rlx {}: {}", command, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    spdlog::error("rlx {}: {}", command, e.what());
  } catch (const std::logic_error& e) {  // invalid_argument, out_of_range, length_error
    spdlog::error("rlx {}: {}", command, e.what());
  } catch (const std::exception& e) {
    spdlog::error("rlx {}: {}", command, e.what());
    return io_code;
  } catch (...) {
    spdlog::error("rlx {}: unknown error", command);
    return io_code;
  }
  return 2;
}

}  // namespace rlx::cli
