#pragma once
// A file written in pieces to a temporary beside it ("<path>.tmp.<pid>") and renamed over it
// by commit(), as write_file_atomic does for a whole string: a reader never sees half a file,
// and one abandoned before commit() (bad input found mid-way) leaves nothing behind: the
// destructor removes the temporary. `rlx simulate` streams its trajectories through it.
#include <cstdio>
#include <string>
#include <string_view>

namespace rlx {

class StreamedFile {
 public:
  // Opens the temporary; throws IoError (core/io/atomic_file.hpp) naming `path`.
  explicit StreamedFile(std::string path);
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  ~StreamedFile();

  void write(std::string_view text);
  // Flushes to disk and renames into place; then removes the temporaries of `path` that a
  // killed writer left. Throws IoError.
  void commit();

 private:
  [[noreturn]] void fail(const char* what) const;
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace rlx
