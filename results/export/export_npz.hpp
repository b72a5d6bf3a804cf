#pragma once
// `rlx export --format npz`: the policy as a NumPy .npz (a zip of .npy files, stored without
// compression, fixed timestamps: the same policy gives the same bytes). Array names follow
// the checkpoint where the checkpoint has them (`actor.0.weight` [out, in] float32,
// `actor.0.bias`, `obs_rms.mean` / `obs_rms.var` float64), so one NumPy function reads either
// file; the rest describes the graph and the env (docs/export.md lists every entry).
#include <cstdint>
#include <string>
#include <vector>

#include "results/export/policy_export.hpp"

namespace rlx {

// One .npy array: dtype descr ("<f4", "<f8", "<i8", "|b1", "<U12"), shape and the raw bytes.
struct NpyArray {
  std::string name, descr;
  std::vector<std::int64_t> shape;
  std::string data;
};

// The arrays of the exported policy, in the order they are written.
std::vector<NpyArray> policy_arrays(const ExportedPolicy& p);
// A .npy file (format 1.0, header padded to 64 bytes) and the .npz holding `arrays`.
std::string npy_bytes(const NpyArray& a);
std::string npz_bytes(const std::vector<NpyArray>& arrays);

}  // namespace rlx
