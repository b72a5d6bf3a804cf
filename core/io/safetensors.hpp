#pragma once
// The safetensors format (https://github.com/huggingface/safetensors): an 8-byte
// little-endian header length N, N bytes of JSON {name: {dtype, shape, data_offsets},
// "__metadata__": {string: string}}, then the tensor bytes. Python reads rlx checkpoints with
// `safetensors.numpy.load_file`. rlx adds metadata "rlx.crc32" over the data section and
// "rlx.header_crc32" over the JSON header (as nlohmann::json dumps it, without that one key),
// so truncation and corruption of either are detected on load. Files without the header
// checksum (checkpoint formats 1 and 2, results/checkpoint/checkpoint_format.hpp) still load; a
// file whose "rlx.format" is kFirstFormatWithHeaderCrc or later must have it. Neither checksum key
// is in the store that parse_safetensors returns.
#include <cstddef>
#include <string>

#include "core/io/tensor_store.hpp"

namespace rlx {

// The checkpoint format (results/checkpoint/checkpoint_format.hpp) that added "rlx.header_crc32".
inline constexpr int kFirstFormatWithHeaderCrc = 3;

// What a checkpoint may declare (docs/reliability.md, input limits): a JSON header of at
// most 100,000,000 bytes (the safetensors format's own limit) and tensors of at most 16 GiB
// in all (a replay buffer of 10^7 transitions of the crane is about 1.7 GB). A file is read
// by these declared sizes, so /dev/zero or an endless pipe never fills memory.
inline constexpr std::size_t kMaxSafetensorsHeaderBytes = 100000000;
inline constexpr std::size_t kMaxCheckpointDataBytes = std::size_t{16} << 30;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string serialize_safetensors(const TensorStore& store);
// Throws CheckpointError naming `what` (the file) on any inconsistency.
TensorStore parse_safetensors(const std::string& bytes, const std::string& what);

// Atomic write (temporary file, fsync, rename) and read: the 8-byte length, the header,
// then exactly the tensor bytes it declares.
void save_safetensors(const std::string& path, const TensorStore& store);
TensorStore load_safetensors(const std::string& path);

}  // namespace rlx
