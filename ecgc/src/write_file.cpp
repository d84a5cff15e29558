// Writing the table so that a reader never sees half a file and a killed build leaves no
// temporary file: the bytes go into an unnamed file (O_TMPFILE) in the target's folder,
// which the kernel frees if the process dies, and get a name only once they are all on
// disk; then that name is renamed over the target. Where O_TMPFILE is not supported (some
// file systems), a named temporary file is used instead.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "ecgc/lower.hpp"

namespace ecgc {
namespace {

namespace fs = std::filesystem;

std::string errno_text() {
  return std::strerror(errno);
}

// Writes all bytes, fixes the mode and flushes; "" or what failed.
std::string write_all(int fd, std::span<const std::byte> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return "cannot write: " + errno_text();
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) return "cannot set permissions: " + errno_text();
  if (::fsync(fd) != 0) return "cannot flush: " + errno_text();
  return "";
}

// Links the unnamed file `fd` as a fresh name beside the target; returns that name or "".
std::string link_unnamed(int fd, const fs::path& dir, const fs::path& target) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = (dir / (target.filename().string() + ".tmp." +
                                     std::to_string(::getpid()) + "." + std::to_string(attempt)))
                                 .string();
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0)
      return name;
    if (errno != EEXIST) return "";
  }
  return "";
}

std::optional<std::string> rename_into_place(const std::string& from, const std::string& to) {
  if (::rename(from.c_str(), to.c_str()) == 0) return std::nullopt;
  std::string msg = "cannot rename " + from + " to " + to + ": " + errno_text();
  ::unlink(from.c_str());
  return msg;
}

// The fallback: a named temporary file from the start.
std::optional<std::string> write_through_named(const std::string& path, const fs::path& dir,
                                               const fs::path& target,
                                               std::span<const std::byte> bytes) {
  std::string tmpl = (dir / (target.filename().string() + ".tmp.XXXXXX")).string();
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return "cannot create a temporary file in " + dir.string() + ": " + errno_text();
  std::string e = write_all(fd, bytes);
  if (::close(fd) != 0 && e.empty()) e = "cannot close: " + errno_text();
  if (!e.empty()) {
    ::unlink(tmpl.c_str());
    return tmpl + ": " + e;
  }
  return rename_into_place(tmpl, path);
}

}  // namespace

std::optional<std::string> write_file_atomically(const std::string& path,
                                                 std::span<const std::byte> bytes) {
  fs::path target(path);
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)
      return write_through_named(path, dir, target, bytes);
    return "cannot create a temporary file in " + dir.string() + ": " + errno_text();
  }
  const std::string e = write_all(fd, bytes);
  const std::string named = e.empty() ? link_unnamed(fd, dir, target) : "";
  ::close(fd);
  if (!e.empty()) return path + ": " + e;
  // Without /proc the unnamed file cannot be linked: write it again with a name.
  if (named.empty()) return write_through_named(path, dir, target, bytes);
  return rename_into_place(named, path);
}

}  // namespace ecgc
