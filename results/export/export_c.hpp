#pragma once
// `rlx export --format c`: a dependency-free C99 header and source holding the policy's
// weights as static const arrays and one function that maps an observation to the plant
// input (docs/export.md). The text depends only on the policy (same checkpoint, same bytes).
#include <string>

#include "results/export/policy_export.hpp"

namespace rlx {

struct CSources {
  std::string header, source;  // <prefix>.h and <prefix>.c
};

// True for a C identifier ([A-Za-z_][A-Za-z0-9_]*), the only prefixes accepted.
bool is_c_identifier(const std::string& s);

// `prefix` names the function (void <prefix>(const float* obs, float* action)), the files
// and every global symbol. Throws std::invalid_argument for a prefix that is no identifier
// or a policy with a non-finite weight.
CSources generate_c(const ExportedPolicy& p, const std::string& prefix);

}  // namespace rlx
