#pragma once
// Test-only fault injection for the file layer (atomic_file, streamed_file): never set
// outside the test suite; it changes no result, only when the process dies or a write fails.
// Read once from the environment:
//   RLX_TEST_KILL_AFTER_WRITE=N    raise a signal once the N-th file (1-based) this process
//                                  writes has all its bytes in its temporary, before fsync;
//   RLX_TEST_KILL_AFTER_FSYNC=N    ... once it is flushed to disk, before its rename;
//   RLX_TEST_KILL_AFTER_RENAME=N   ... right after its rename (the file is in place);
//   RLX_TEST_KILL_RENAME_MATCH=S   count only files whose path contains S (all three);
//   RLX_TEST_KILL_SIGNAL=SIG       the signal: 9 (SIGKILL, the default), 15 or 2;
//   RLX_TEST_ENOSPC_AFTER_BYTES=N  writes fail with ENOSPC ("No space left on device") once
//                                  this process has written N bytes here: a full disk.
// tests/test_resume_kill.cpp and tests/test_kill_first_write.cpp kill runs with them.
#include <cstddef>
#include <string>

namespace rlx::fault {

enum class Stage { written, synced, renamed };

// Whether this write of `n` bytes is to fail as on a full disk.
bool disk_full(std::size_t n);
// The file `path` reached `stage`: raises the signal when a kill setting says so.
void reached(Stage stage, const std::string& path);

}  // namespace rlx::fault
