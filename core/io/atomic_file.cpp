#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/io/fault_injection.hpp"
#include "core/io/temporaries.hpp"

namespace rlx {
namespace {

namespace fs = std::filesystem;

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself is what makes a file appear whole
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void create_directory(const std::string& dir) {
  std::error_code ec;
  // The nearest existing ancestor must be a directory ("--out results.csv/x" names a file).
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw IoError("cannot create directory '" + dir + "': '" + p.string() +
                      "' is a file; expected a directory");
      break;
    }
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw IoError("cannot create directory '" + dir + "': a file of that name is in the way");
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.has_parent_path()) create_directory(target.parent_path().string());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& what) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + what + ": " + err);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t done = 0;
  while (done < content.size()) {
    const std::size_t want = content.size() - done;
    ssize_t n = -1;
    if (fault::disk_full(want))
      errno = ENOSPC;
    else
      n = ::write(fd, content.data() + done, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      errno = e;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  fault::reached(fault::Stage::written, path);
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    fail("fsync");
  }
  fault::reached(fault::Stage::synced, path);
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  fault::reached(fault::Stage::renamed, path);
  remove_stale_temporaries_of(path);  // what a writer killed before this one left
}

void remove_file_durably(const std::string& path) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return;
    throw IoError("cannot remove '" + path + "': " + std::strerror(errno));
  }
  sync_directory(fs::path(path).parent_path());
}

}  // namespace rlx
