// Checked, atomic and whole-line writes on POSIX file descriptors.
#include "harness/safe_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace mps {

namespace fs = std::filesystem;

namespace {

long long g_written = 0;  // bytes written through write_all, for the injected limit
bool g_suppressed = false;

[[noreturn]] void fail(const std::string& what, const fs::path& file, int error) {
  throw IoError(what + " " + file.string() + ": " + std::strerror(error));
}

// Writes all of data or returns the errno of the failure (0 on success).
int write_all(int fd, const char* data, std::size_t size) {
  const long long limit = injected_io_limit();
  std::size_t allowed = size;
  if (limit >= 0) allowed = g_written >= limit ? 0 : std::min<std::size_t>(size, limit - g_written);
  std::size_t done = 0;
  while (done < allowed) {
    const ssize_t n = ::write(fd, data + done, allowed - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
    g_written += n;
  }
  return allowed < size ? ENOSPC : 0;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0)
    return;  // the rename has happened; a directory that cannot be opened cannot be synced
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

long long injected_io_limit() {
  static const long long limit = [] {
    const char* v = std::getenv("MPS_IO_FAIL_AFTER_BYTES");
    return v && *v ? std::atoll(v) : -1LL;
  }();
  return limit;
}

void set_output_suppressed(bool suppressed) {
  g_suppressed = suppressed;
}

void replace_file(const fs::path& file, std::string_view content) {
  if (g_suppressed) return;
  const fs::path dir = file.parent_path();
  const fs::path tmp = (dir.empty() ? fs::path(".") : dir) /
                       ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", tmp, errno);
  int error = write_all(fd, content.data(), content.size());
  if (!error && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (!error && ::rename(tmp.c_str(), file.c_str()) != 0) error = errno;
  if (error) {
    ::unlink(tmp.c_str());
    fail("cannot write", file, error);
  }
  sync_directory(dir);
}

RecordLog::RecordLog(fs::path file) : file_(std::move(file)) {
  if (g_suppressed) return;
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot open", file_, errno);
}

RecordLog::~RecordLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordLog::append(std::string_view line) {
  if (fd_ < 0) return;  // suppressed
  std::string whole(line);
  whole += '\n';
  struct stat before {};
  if (::fstat(fd_, &before) != 0) fail("cannot append to", file_, errno);
  if (const int error = write_all(fd_, whole.data(), whole.size())) {
    // A part of the line may have reached the file: cut it off, the file keeps whole records.
    (void)::ftruncate(fd_, before.st_size);
    fail("cannot append to", file_, error);
  }
}

void RecordLog::sync() {
  if (fd_ < 0) return;
  if (::fsync(fd_) != 0) fail("cannot sync", file_, errno);
}

std::string writable_directory_problem(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create directory " + dir.string() + ": " + ec.message();
  if (!fs::is_directory(dir)) return dir.string() + " is not a directory";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "cannot write in " + dir.string() + ": " + std::strerror(errno);
  return "";
}

}  // namespace mps
