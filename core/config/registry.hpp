#pragma once
// The one lookup every registry (plants, reward terms, learners, integrators) uses: an
// explicit list of entries, found by name, an unknown name answered with the nearest valid
// one and the full list.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/names.hpp"

namespace rlx {

// Names of `entries` in registry order; `name_of(entry)` gives an entry's name.
template <class Entry, class NameOf>
std::vector<std::string> registry_names(const std::vector<Entry>& entries, NameOf name_of) {
  std::vector<std::string> out;
  for (const Entry& e : entries) out.push_back(name_of(e));
  return out;
}

// The entry called `name`; throws std::invalid_argument("unknown <what> 'x' (did you mean
// 'y'?); valid: ...") otherwise.
template <class Entry, class NameOf>
const Entry& find_registered(const std::vector<Entry>& entries, const std::string& name,
                             const std::string& what, NameOf name_of) {
  for (const Entry& e : entries)
    if (name_of(e) == name) return e;
  throw std::invalid_argument(unknown_name_message(what, name, registry_names(entries, name_of)));
}

}  // namespace rlx
