#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace shearbox {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what, int error) {
  throw std::runtime_error(
      fmt::format("cannot write '{}': {}: {}", path.string(), what, std::strerror(error)));
}

// Unique per process and call, so that concurrent writers of one target do not share a
// temporary (the last rename wins, each rename is whole).
std::filesystem::path temporary_for(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::filesystem::path tmp = path;
  tmp += fmt::format(".tmp.{}.{}", static_cast<long>(::getpid()), counter++);
  return tmp;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content, Durability durability) {
  const std::filesystem::path tmp = temporary_for(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, fmt::format("cannot create '{}'", tmp.string()), errno);

  auto abandon = [&](std::string_view what, int error) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, what, error);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  // Without the fsync a power cut after the rename could leave an empty file under the new name.
  if (durability == Durability::durable && ::fsync(fd) != 0) abandon("fsync failed", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "close failed", error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "rename failed", error);
  }
  if (durability != Durability::durable) return;
  // Makes the rename itself durable; a failure here cannot undo it, so it is not an error.
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void sync_file_system(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(folder, "cannot open the folder to sync it", errno);
  if (::syncfs(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail(folder, "syncfs failed", error);
  }
  ::close(fd);
}

}  // namespace shearbox
