#pragma once
// The safetensors format (https://github.com/huggingface/safetensors): an 8-byte
// little-endian header length N, N bytes of JSON {name: {dtype, shape, data_offsets},
// "__metadata__": {string: string}}, then the tensor bytes. Python reads rlx checkpoints with
// `safetensors.numpy.load_file`. rlx adds metadata "rlx.crc32" over the data section and
// "rlx.header_crc32" over the JSON header without those two keys, so truncation and
// corruption are detected on load.
#include <string>

#include "core/io/tensor_store.hpp"

namespace rlx {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string serialize_safetensors(const TensorStore& store);
// Throws CheckpointError naming `what` (the file) on any inconsistency.
TensorStore parse_safetensors(const std::string& bytes, const std::string& what);

// Atomic write (temporary file, fsync, rename) and read.
void save_safetensors(const std::string& path, const TensorStore& store);
TensorStore load_safetensors(const std::string& path);

}  // namespace rlx
