#include "core/io/streamed_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/io/atomic_file.hpp"
#include "core/io/fault_injection.hpp"
#include "core/io/temporaries.hpp"

namespace rlx {

StreamedFile::StreamedFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) fail("open");
}

StreamedFile::~StreamedFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) std::remove(tmp_.c_str());
}

void StreamedFile::write(std::string_view text) {
  if (fault::disk_full(text.size())) {
    errno = ENOSPC;
    fail("write");
  }
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write");
}

void StreamedFile::commit() {
  if (std::fflush(file_) != 0) fail("write");
  fault::reached(fault::Stage::written, path_);
  if (::fsync(::fileno(file_)) != 0) fail("fsync");
  fault::reached(fault::Stage::synced, path_);
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) fail("close");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("rename");
  committed_ = true;
  fault::reached(fault::Stage::renamed, path_);
  remove_stale_temporaries_of(path_);
}

void StreamedFile::fail(const char* what) const {
  throw IoError("cannot write '" + path_ + "': " + what + ": " + std::strerror(errno));
}

}  // namespace rlx
