#include "results/export/export_npz.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace rlx {
namespace {

template <class T>
void append_raw(std::string& out, const T& v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // little-endian hosts only (x86-64, aarch64)
  out.append(b, sizeof(T));
}

void put16(std::string& out, std::uint16_t v) { append_raw(out, v); }
void put32(std::string& out, std::uint32_t v) { append_raw(out, v); }

template <class T>
NpyArray numeric(const std::string& name, const char* descr, const std::vector<T>& v,
                 std::vector<std::int64_t> shape) {
  NpyArray a{name, descr, std::move(shape), {}};
  for (const T& x : v) append_raw(a.data, x);
  return a;
}

template <class T>
NpyArray scalar(const std::string& name, const char* descr, T v) {
  return numeric(name, descr, std::vector<T>{v}, {});
}

// UTF-8 to the code points NumPy's '<U' dtype stores (UTF-32LE).
std::vector<std::uint32_t> code_points(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    std::uint32_t cp = n == 1 ? c : c & (0x3Fu >> (n - 1));
    for (int k = 1; k < n && i + static_cast<std::size_t>(k) < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3Fu);
    out.push_back(cp);
    i += static_cast<std::size_t>(n);
  }
  return out;
}

NpyArray strings(const std::string& name, const std::vector<std::string>& v, bool as_scalar) {
  std::size_t width = 1;
  std::vector<std::vector<std::uint32_t>> cps;
  for (const auto& s : v) {
    cps.push_back(code_points(s));
    width = std::max(width, cps.back().size());
  }
  NpyArray a{name, "<U" + std::to_string(width), {}, {}};
  if (!as_scalar) a.shape = {static_cast<std::int64_t>(v.size())};
  for (const auto& c : cps)
    for (std::size_t k = 0; k < width; ++k) append_raw(a.data, k < c.size() ? c[k] : 0u);
  return a;
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += std::to_string(shape[i]) + ", ";
  if (shape.size() > 1) s.resize(s.size() - 2);  // (3,) keeps its comma, (64, 3) does not
  if (shape.size() == 1) s.resize(s.size() - 1);
  return s + ")";
}

}  // namespace

std::vector<NpyArray> policy_arrays(const ExportedPolicy& p) {
  const PolicyGraph& g = p.graph;
  std::vector<NpyArray> out;
  out.push_back(strings("scenario", {p.scenario_name}, true));
  out.push_back(strings("learner", {p.learner}, true));
  out.push_back(scalar<std::int64_t>("trained_steps", "<i8", p.trained_steps));
  out.push_back(strings("network", {g.network}, true));
  out.push_back(
      scalar<std::int64_t>("n_layers", "<i8", static_cast<std::int64_t>(g.layers.size())));
  std::vector<std::string> acts;
  for (std::size_t l = 0; l < g.layers.size(); ++l) {
    const PolicyLayer& L = g.layers[l];
    const std::string base = g.network + "." + std::to_string(l);
    out.push_back(numeric(base + ".weight", "<f4", L.weight, {L.out, L.in}));
    out.push_back(numeric(base + ".bias", "<f4", L.bias, {L.out}));
    acts.push_back(nn::to_string(L.activation));
  }
  out.push_back(strings("activations", acts, false));
  out.push_back(scalar<std::uint8_t>("normalize_obs", "|b1", g.obs_norm ? 1 : 0));
  if (g.obs_norm) {
    const auto n = static_cast<std::int64_t>(g.obs_norm->mean.size());
    out.push_back(numeric("obs_rms.mean", "<f8", g.obs_norm->mean, {n}));
    out.push_back(numeric("obs_rms.var", "<f8", g.obs_norm->var, {n}));
    out.push_back(scalar("clip_obs", "<f8", g.obs_norm->clip));
    out.push_back(scalar("obs_epsilon", "<f8", g.obs_norm->epsilon));
  }
  out.push_back(strings("head", {to_string(g.head)}, true));
  out.push_back(scalar<std::int64_t>("action_begin", "<i8", g.action_begin));
  out.push_back(scalar<std::int64_t>("action_rows", "<i8", g.action_rows));
  if (g.head == PolicyHead::kGoldenSection)
    out.push_back(scalar("golden_tol", "<f4", g.golden_tol));
  out.push_back(strings("obs_names", p.obs_names, false));
  out.push_back(strings("obs_units", p.obs_units, false));
  const ChannelColumns in = channel_columns(p.inputs);
  const auto m = static_cast<std::int64_t>(p.inputs.size());
  out.push_back(strings("input_names", in.names, false));
  out.push_back(strings("input_units", in.units, false));
  out.push_back(numeric("input_lo", "<f8", in.lo, {m}));
  out.push_back(numeric("input_hi", "<f8", in.hi, {m}));
  out.push_back(scalar<std::uint8_t>("normalize_actions", "|b1", p.normalize_actions ? 1 : 0));
  if (!p.discrete_actions.empty()) {
    std::vector<double> table;
    for (const auto& row : p.discrete_actions) table.insert(table.end(), row.begin(), row.end());
    out.push_back(numeric("discrete_actions", "<f8", table,
                          {static_cast<std::int64_t>(p.discrete_actions.size()), m}));
  }
  return out;
}

std::string npy_bytes(const NpyArray& a) {
  std::string header = "{'descr': '" + a.descr +
                       "', 'fortran_order': False, 'shape': " + shape_text(a.shape) + ", }";
  // NumPy pads magic (6) + version (2) + length (2) + header + '\n' to a multiple of 64.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  put16(out, static_cast<std::uint16_t>(header.size()));
  return out + header + a.data;
}

std::string npz_bytes(const std::vector<NpyArray>& arrays) {
  // A zip archive of stored (method 0) members, PKWARE APPNOTE 4.3: local headers with the
  // data, then the central directory and its end record. Date 1980-01-01 00:00 throughout.
  constexpr std::uint16_t kDate = (0 << 9) | (1 << 5) | 1, kTime = 0;
  std::string zip, central;
  for (const NpyArray& a : arrays) {
    const std::string name = a.name + ".npy";
    const std::string data = npy_bytes(a);
    if (zip.size() > 0xFFFFFFF0u || data.size() > 0xFFFFFFF0u)
      throw std::runtime_error("npz: the policy is too large for a zip without zip64");
    const auto crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    const auto offset = static_cast<std::uint32_t>(zip.size());
    const auto size = static_cast<std::uint32_t>(data.size());
    put32(zip, 0x04034b50);
    put16(zip, 20);  // version needed: 2.0
    put16(zip, 0);   // flags
    put16(zip, 0);   // stored
    put16(zip, kTime);
    put16(zip, kDate);
    put32(zip, crc);
    put32(zip, size);
    put32(zip, size);
    put16(zip, static_cast<std::uint16_t>(name.size()));
    put16(zip, 0);
    zip += name;
    zip += data;

    put32(central, 0x02014b50);
    put16(central, 20);  // made by: 2.0, MS-DOS attributes
    put16(central, 20);
    put16(central, 0);
    put16(central, 0);
    put16(central, kTime);
    put16(central, kDate);
    put32(central, crc);
    put32(central, size);
    put32(central, size);
    put16(central, static_cast<std::uint16_t>(name.size()));
    put16(central, 0);  // extra
    put16(central, 0);  // comment
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, 0);  // external attributes
    put32(central, offset);
    central += name;
  }
  const auto cd_offset = static_cast<std::uint32_t>(zip.size());
  const auto cd_size = static_cast<std::uint32_t>(central.size());
  zip += central;
  put32(zip, 0x06054b50);
  put16(zip, 0);
  put16(zip, 0);
  put16(zip, static_cast<std::uint16_t>(arrays.size()));
  put16(zip, static_cast<std::uint16_t>(arrays.size()));
  put32(zip, cd_size);
  put32(zip, cd_offset);
  put16(zip, 0);
  return zip;
}

}  // namespace rlx
