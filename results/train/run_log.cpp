#include "results/train/run_log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

namespace rlx {

std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir) {
  try {
    auto sink = std::make_shared<spdlog::sinks::basic_file_sink_st>(dir + "/run.log", false);
    auto log = std::make_shared<spdlog::logger>("run", std::move(sink));
    log->set_pattern("%Y-%m-%d %H:%M:%S.%e %l: %v");
    log->set_level(spdlog::level::info);
    log->flush_on(spdlog::level::info);  // a killed trial keeps its log up to the kill
    return log;
  } catch (const spdlog::spdlog_ex& e) {
    throw std::runtime_error(dir + "/run.log: " + e.what());
  }
}

}  // namespace rlx
