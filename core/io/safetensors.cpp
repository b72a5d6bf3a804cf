#include "core/io/safetensors.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"

namespace rlx {
namespace {

std::size_t dtype_size(Tensor::DType d) {
  switch (d) {
    case Tensor::DType::F32:
      return 4;
    case Tensor::DType::F64:
      return 8;
    case Tensor::DType::I64:
      return 8;
    case Tensor::DType::U8:
      return 1;
  }
  return 1;
}

std::string crc_of(const std::string& s, std::size_t from) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(s.data() + from),
              static_cast<uInt>(s.size() - from));
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08lx", crc);
  return buf;
}

constexpr const char* kDataCrc = "rlx.crc32";
constexpr const char* kHeaderCrc = "rlx.header_crc32";

// CRC-32 of the header as nlohmann::json writes it (keys sorted, no spaces) without the
// header checksum itself: a parsed header dumps back to the same text, so any changed
// byte of a name, shape, offset or metadata value changes it.
std::string header_crc(nlohmann::json header) {
  header["__metadata__"].erase(kHeaderCrc);
  return crc_of(header.dump(), 0);
}

// The rlx.format number of a metadata value ("3"), 0 when absent or not a whole number.
int format_number(const std::map<std::string, std::string>& meta) {
  const auto it = meta.find("rlx.format");
  if (it == meta.end() || it->second.empty() || it->second.size() > 6 ||
      it->second.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return std::stoi(it->second);
}

}  // namespace

std::string serialize_safetensors(const TensorStore& store) {
  nlohmann::json header = nlohmann::json::object();
  std::string data;
  for (const auto& [name, t] : store.tensors()) {  // std::map: sorted, deterministic
    const std::size_t begin = data.size();
    data.append(reinterpret_cast<const char*>(t.bytes.data()), t.bytes.size());
    header[name] = {
        {"dtype", dtype_name(t.dtype)}, {"shape", t.shape}, {"data_offsets", {begin, data.size()}}};
  }
  nlohmann::json meta = nlohmann::json::object();
  for (const auto& [k, v] : store.metadata())
    if (k != kDataCrc && k != kHeaderCrc) meta[k] = v;
  meta[kDataCrc] = crc_of(data, 0);
  header["__metadata__"] = meta;
  header["__metadata__"][kHeaderCrc] = header_crc(header);
  std::string json = header.dump();
  while ((8 + json.size()) % 8 != 0) json += ' ';  // align the data section to 8 bytes
  std::string out(8, '\0');
  const std::uint64_t n = json.size();
  for (int i = 0; i < 8; ++i)
    out[static_cast<std::size_t>(i)] = static_cast<char>((n >> (8 * i)) & 0xff);
  return out + json + data;
}

namespace {

std::string header_over_limit(const std::string& what, std::uint64_t n) {
  return fmt::format(
      "'{}' is not a valid rlx checkpoint: header length {} is over the {}-byte header limit "
      "of the safetensors format",
      what, n, kMaxSafetensorsHeaderBytes);
}

}  // namespace

TensorStore parse_safetensors(const std::string& bytes, const std::string& what) {
  auto fail = [&](const std::string& why) -> void {
    throw CheckpointError("'" + what + "' is not a valid rlx checkpoint: " + why);
  };
  if (bytes.size() < 8) fail("file is " + std::to_string(bytes.size()) + " bytes long (truncated)");
  std::uint64_t n = 0;
  for (int i = 0; i < 8; ++i)
    n |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]))
         << (8 * i);
  // A safetensors file is an 8-byte length and a JSON object: anything else (a CSV, a YAML
  // file, text) is no checkpoint at all, which says more than a nonsensical length.
  if (bytes.size() < 10 || bytes[8] != '{')
    throw CheckpointError("'" + what +
                          "' is not a safetensors file (no JSON header after the 8-byte length; "
                          "expected a checkpoint.safetensors written by rlx train)");
  if (n > kMaxSafetensorsHeaderBytes) throw CheckpointError(header_over_limit(what, n));
  if (n > bytes.size() - 8)
    fail("header length " + std::to_string(n) + " exceeds the file (truncated)");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(8, n));
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("header is not JSON (") + e.what() + ")");
  }
  const std::size_t data_start = 8 + n;
  const std::string data = bytes.substr(data_start);
  TensorStore store;
  try {
    if (header.contains("__metadata__"))
      for (const auto& [k, v] : header["__metadata__"].items())
        store.metadata()[k] = v.get<std::string>();
    const auto crc = store.metadata().find(kDataCrc);
    if (crc == store.metadata().end()) fail("no rlx.crc32 checksum in the metadata");
    if (crc->second != crc_of(data, 0))
      fail("checksum mismatch (the file is truncated or corrupted)");
    store.metadata().erase(kDataCrc);
    // Checkpoint format 3 added the header checksum; files of formats 1 and 2 (without it)
    // still load, but a file claiming format 3 or later must carry it.
    const auto hcrc = store.metadata().find(kHeaderCrc);
    if (hcrc != store.metadata().end()) {
      if (hcrc->second != header_crc(header))
        fail(
            "header checksum mismatch (the JSON header, which holds the stored scenario, "
            "was edited or corrupted)");
      store.metadata().erase(hcrc);
    } else if (format_number(store.metadata()) >= kFirstFormatWithHeaderCrc) {
      fail("no rlx.header_crc32 checksum in the header of a format " +
           store.metadata().at("rlx.format") + " file (the header was edited or corrupted)");
    }
    for (const auto& [name, info] : header.items()) {
      if (name == "__metadata__") continue;
      Tensor t;
      const std::string dt = info.at("dtype").get<std::string>();
      if (dt == "F32")
        t.dtype = Tensor::DType::F32;
      else if (dt == "F64")
        t.dtype = Tensor::DType::F64;
      else if (dt == "I64")
        t.dtype = Tensor::DType::I64;
      else if (dt == "U8")
        t.dtype = Tensor::DType::U8;
      else
        fail("tensor '" + name + "' has unsupported dtype " + dt);
      t.shape = info.at("shape").get<std::vector<std::int64_t>>();
      const auto off = info.at("data_offsets").get<std::vector<std::size_t>>();
      if (off.size() != 2 || off[0] > off[1] || off[1] > data.size())
        fail("tensor '" + name + "' lies outside the data section");
      // Each dimension is checked before the product, so a huge or negative one cannot wrap
      // the element count round to a size that matches.
      std::size_t count = 1;
      for (auto d : t.shape) {
        if (d < 0 || static_cast<std::uint64_t>(d) > data.size())
          fail("tensor '" + name + "' has dimension " + std::to_string(d) + ", outside [0, " +
               std::to_string(data.size()) + "]");
        count *= static_cast<std::size_t>(d);
        if (count > data.size()) fail("tensor '" + name + "' is larger than the data section");
      }
      if (count * dtype_size(t.dtype) != off[1] - off[0])
        fail("tensor '" + name + "' size does not match its shape");
      t.bytes.assign(data.begin() + static_cast<std::ptrdiff_t>(off[0]),
                     data.begin() + static_cast<std::ptrdiff_t>(off[1]));
      store.tensors()[name] = std::move(t);
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("malformed header (") + e.what() + ")");
  }
  return store;
}

void save_safetensors(const std::string& path, const TensorStore& store) {
  write_file_atomic(path, serialize_safetensors(store));
}

TensorStore load_safetensors(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CheckpointError("'" + path + "' is a directory; expected a checkpoint.safetensors");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot open checkpoint '" + path + "': " + std::strerror(errno));
  // Up to `n` more bytes onto `bytes`, in pieces (a short file ends the reading early).
  std::string bytes;
  auto read_more = [&](std::uint64_t n) {
    char buf[1 << 16];
    while (n > 0 && in) {
      in.read(buf, static_cast<std::streamsize>(std::min<std::uint64_t>(n, sizeof buf)));
      const auto got = static_cast<std::size_t>(in.gcount());
      bytes.append(buf, got);
      n -= got;
    }
  };
  read_more(9);  // the length and the header's first byte
  if (bytes.size() < 9 || bytes[8] != '{') return parse_safetensors(bytes, path);  // its message
  std::uint64_t n = 0;
  for (int i = 0; i < 8; ++i)
    n |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]))
         << (8 * i);
  if (n == 0) return parse_safetensors(bytes, path);  // no header: its message
  if (n > kMaxSafetensorsHeaderBytes) throw CheckpointError(header_over_limit(path, n));
  read_more(n - 1);
  if (bytes.size() < 8 + n) return parse_safetensors(bytes, path);  // truncated
  // The tensor bytes the header declares: the end of the last tensor.
  std::uint64_t declared = 0;
  try {
    const nlohmann::json header = nlohmann::json::parse(bytes.substr(8, n));
    for (const auto& [name, info] : header.items())
      if (name != "__metadata__")
        declared = std::max(declared, info.at("data_offsets").at(1).get<std::uint64_t>());
  } catch (const nlohmann::json::exception&) {
    return parse_safetensors(bytes, path);  // names what is wrong with the header
  }
  if (declared > kMaxCheckpointDataBytes)
    throw CheckpointError(fmt::format(
        "'{}' is not a valid rlx checkpoint: its header declares {} bytes of tensors, over the "
        "{} checkpoint limit",
        path, declared, size_text(kMaxCheckpointDataBytes)));
  read_more(declared + 1);  // one byte past them: a longer file fails the checksum
  return parse_safetensors(bytes, path);
}

}  // namespace rlx
