#include "results/export/export_run.hpp"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "core/io/atomic_file.hpp"
#include "results/export/export_c.hpp"
#include "results/export/export_npz.hpp"

namespace rlx {

ExportOutcome export_policy(const std::string& checkpoint, const ExportOptions& opt) {
  if (opt.format != "c" && opt.format != "npz")
    throw std::invalid_argument("--format '" + opt.format + "' is not one of: c, npz");
  if (opt.format == "c" && !is_c_identifier(opt.prefix))
    throw std::invalid_argument("--name '" + opt.prefix +
                                "' is not a C identifier ([A-Za-z_][A-Za-z0-9_]*)");
  ExportOutcome out;
  out.policy = load_exported_policy(checkpoint);
  std::vector<std::pair<std::string, std::string>> files;  // path, content
  const std::filesystem::path dir(opt.out_dir);
  if (opt.format == "c") {
    CSources src = generate_c(out.policy, opt.prefix);
    files.emplace_back((dir / (opt.prefix + ".h")).string(), std::move(src.header));
    files.emplace_back((dir / (opt.prefix + ".c")).string(), std::move(src.source));
  } else {
    files.emplace_back((dir / "policy.npz").string(), npz_bytes(policy_arrays(out.policy)));
  }
  for (const auto& [path, content] : files) {
    write_file_atomic(path, content);
    out.files.push_back(path);
  }
  return out;
}

}  // namespace rlx
