// Writes that either complete or leave what was there: atomic replacement, whole-line appends,
// every system call checked (a full disk or an I/O error becomes IoError, exit code 4).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mps {

// A write that failed (disk full, I/O error, permission lost mid-run). What was written before
// is intact; the message names the file and the system's reason.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Replaces file with content: a temporary in the same directory, written, fsynced, renamed over
// the file, and the directory fsynced. On any failure the temporary is removed, the old file is
// untouched and IoError is thrown.
void replace_file(const std::filesystem::path& file, std::string_view content);

// An append-only file of records, one per line. Each append is one write of the whole line; a
// short or failed write is cut back off, so the file always ends with whole lines.
class RecordLog {
 public:
  explicit RecordLog(std::filesystem::path file);  // opens for appending, creating it; IoError
  ~RecordLog();
  RecordLog(const RecordLog&) = delete;
  RecordLog& operator=(const RecordLog&) = delete;
  void append(std::string_view line);  // adds the newline
  void sync();                         // fsync: the records so far survive a crash
  const std::filesystem::path& path() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

// Empty when a file can be created in dir (made if missing), else why not: checked before a
// long run so that a bad output path fails at once rather than after the run.
std::string writable_directory_problem(const std::filesystem::path& dir);

// Every write above becomes a no-op: the ranks of an MPI job other than rank 0, which compute
// the same records and files, leave writing them to rank 0.
void set_output_suppressed(bool suppressed);

// MPS_IO_FAIL_AFTER_BYTES=N (tests only): every checked write fails with "no space left" once
// N bytes have been written in total, the last write cut short, as a full disk does.
long long injected_io_limit();

}  // namespace mps
