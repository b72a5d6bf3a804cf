#pragma once
// TensorBoard event files (`rlx train --tensorboard DIR`): scalars as TensorFlow writes them,
// so TensorBoard, tbparse or tf.compat.v1.train.summary_iterator read them without TensorFlow
// on the writing side. A file is a sequence of TFRecords
//   uint64 length, uint32 masked_crc32c(length), bytes[length], uint32 masked_crc32c(bytes)
// (little endian; masked = rotate-right-15 of the CRC-32C plus 0xa282ead8, TensorFlow's
// core/lib/hash/crc32c.h), each holding one Event protocol buffer
// (tensorflow/core/util/event.proto): wall_time (1, double), step (2, int64), file_version (3)
// in the first record, summary (5) with one Value {tag (1), simple_value (2, float)}.
// The CRC is Boost.CRC's; the few protobuf fields are encoded here (no protobuf dependency).
#include <cstdint>
#include <fstream>
#include <string>

namespace rlx {

namespace tensorboard {
// CRC-32C (Castagnoli) of the bytes, and TensorFlow's masked form of it.
std::uint32_t crc32c(const std::string& bytes);
std::uint32_t masked_crc32c(const std::string& bytes);
// One framed record around `payload`.
std::string record(const std::string& payload);
// The Event bytes of one scalar, and of the file_version event a file starts with.
std::string scalar_event(const std::string& tag, std::int64_t step, float value, double wall_time);
std::string file_version_event(double wall_time);
}  // namespace tensorboard

class TensorBoardWriter {
 public:
  // Creates `dir` and a new file events.out.tfevents.<unix seconds>.rlx.<pid> in it (a resumed
  // run adds a file; TensorBoard reads a directory's files in name order). Throws IoError.
  explicit TensorBoardWriter(const std::string& dir);
  void scalar(const std::string& tag, long step, double value);
  // Makes what was written so far visible to a running TensorBoard. Throws IoError.
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace rlx
