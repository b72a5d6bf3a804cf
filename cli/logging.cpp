#include "cli/logging.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <stdexcept>

#include "core/config/names.hpp"

namespace rlx::cli {
namespace {

bool g_progress = true;  // set once in main() before any thread starts

// %* in the pattern: "error: " / "warning: " before those levels, nothing before info, so
// error lines read like a compiler's ("scenario.yaml:3:5: plant.dt: ...").
class LevelPrefix final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    const char* p = "";
    switch (msg.level) {
      case spdlog::level::critical:
      case spdlog::level::err:
        p = "error: ";
        break;
      case spdlog::level::warn:
        p = "warning: ";
        break;
      case spdlog::level::debug:
        p = "debug: ";
        break;
      case spdlog::level::trace:
        p = "trace: ";
        break;
      default:
        break;
    }
    dest.append(p, p + std::char_traits<char>::length(p));
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<LevelPrefix>();
  }
};

}  // namespace

void setup_logging(const std::string& level, bool quiet) {
  const std::vector<std::string> names{"trace", "debug", "info", "warn", "error", "off"};
  auto lvl = spdlog::level::from_str(level);
  if (level != "off" && lvl == spdlog::level::off)
    throw std::invalid_argument(unknown_name_message("--log-level", level, names));
  if (quiet && lvl < spdlog::level::warn) lvl = spdlog::level::warn;
  g_progress = !quiet;

  auto logger = spdlog::stderr_logger_mt("rlx");
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<LevelPrefix>('*').set_pattern("%*%v");
  logger->set_formatter(std::move(formatter));
  logger->set_level(lvl);
  logger->flush_on(spdlog::level::trace);  // diagnostics are rare; never lose one to a crash
  spdlog::set_default_logger(std::move(logger));
}

bool progress_enabled() { return g_progress; }

}  // namespace rlx::cli
