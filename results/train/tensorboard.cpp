#include "results/train/tensorboard.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <boost/crc.hpp>
#include <chrono>
#include <cstring>

#include "core/io/atomic_file.hpp"

namespace rlx {
namespace tensorboard {
namespace {

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

// A length-delimited field (wire type 2).
void put_bytes(std::string& out, int field, const std::string& bytes) {
  put_varint(out, static_cast<std::uint64_t>(field) << 3 | 2);
  put_varint(out, bytes.size());
  out += bytes;
}

std::string event_head(double wall_time, std::int64_t step) {
  std::string e;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &wall_time, sizeof bits);
  put_varint(e, 1 << 3 | 1);  // wall_time: fixed64
  put_le(e, bits, 8);
  if (step != 0) {  // proto3 leaves a zero out
    put_varint(e, 2 << 3 | 0);
    put_varint(e, static_cast<std::uint64_t>(step));
  }
  return e;
}

double unix_seconds() {
  using clock = std::chrono::system_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

}  // namespace

std::uint32_t crc32c(const std::string& bytes) {
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

std::uint32_t masked_crc32c(const std::string& bytes) {
  const std::uint32_t c = crc32c(bytes);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

std::string record(const std::string& payload) {
  std::string len;
  put_le(len, payload.size(), 8);
  std::string out = len;
  put_le(out, masked_crc32c(len), 4);
  out += payload;
  put_le(out, masked_crc32c(payload), 4);
  return out;
}

std::string scalar_event(const std::string& tag, std::int64_t step, float value, double wall_time) {
  std::string v;
  put_bytes(v, 1, tag);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put_varint(v, 2 << 3 | 5);  // simple_value: fixed32
  put_le(v, bits, 4);
  std::string summary;
  put_bytes(summary, 1, v);
  std::string e = event_head(wall_time, step);
  put_bytes(e, 5, summary);
  return e;
}

std::string file_version_event(double wall_time) {
  std::string e = event_head(wall_time, 0);
  put_bytes(e, 3, "brain.Event:2");
  return e;
}

}  // namespace tensorboard

TensorBoardWriter::TensorBoardWriter(const std::string& dir) {
  create_directory(dir);
  const double now = tensorboard::unix_seconds();
  path_ = fmt::format("{}/events.out.tfevents.{}.rlx.{}", dir, static_cast<long>(now),
                      static_cast<long>(::getpid()));
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw IoError("cannot open '" + path_ + "' for writing");
  out_ << tensorboard::record(tensorboard::file_version_event(now));
}

void TensorBoardWriter::scalar(const std::string& tag, long step, double value) {
  out_ << tensorboard::record(
      tensorboard::scalar_event(tag, step, static_cast<float>(value), tensorboard::unix_seconds()));
}

void TensorBoardWriter::flush() {
  out_.flush();
  if (!out_) throw IoError("cannot write '" + path_ + "'");
}

}  // namespace rlx
