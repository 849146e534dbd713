#include "common/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "partfeed/errors.h"

namespace partfeed::cli {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw Error("cannot write " + path + ": " + reason);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

void check_writable(const std::string& path) {
  if (path.empty()) throw Error("cannot write an output file with an empty name");
  if (path.back() == '/') fail(path, "names a folder, not a file");
  struct stat target {};
  if (stat(path.c_str(), &target) == 0) {
    if (S_ISDIR(target.st_mode)) fail(path, "is a folder");
    // The file is replaced by renaming, which a device or pipe cannot take.
    if (!S_ISREG(target.st_mode)) fail(path, "is not a regular file");
  }
  const std::string folder = folder_of(path);
  struct stat dir {};
  if (stat(folder.c_str(), &dir) != 0) fail(path, "folder " + folder + ": " + std::strerror(errno));
  if (!S_ISDIR(dir.st_mode)) fail(path, folder + " is not a folder");
  if (access(folder.c_str(), W_OK | X_OK) != 0) fail(path, "folder " + folder + " is not writable: " + std::strerror(errno));
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  check_writable(path);
  std::string pattern = path + ".tmpXXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) fail(path, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
  const std::string temporary = name.data();
  auto give_up = [&](const std::string& what) {
    const std::string reason = what + ": " + std::strerror(errno);
    close(fd);
    std::remove(temporary.c_str());
    fail(path, reason);
  };

  // mkstemp makes the file private (0600); a drawing is an ordinary file.
  const mode_t mask = umask(0);
  umask(mask);
  if (fchmod(fd, 0666 & ~mask) != 0) give_up("cannot set permissions");
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      give_up("write failed");
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  // On disk before the rename, so that a crash leaves the old file or the new one.
  if (fsync(fd) != 0) give_up("cannot flush to disk");
  if (close(fd) != 0) {
    const std::string reason = std::string("write failed: ") + std::strerror(errno);
    std::remove(temporary.c_str());
    fail(path, reason);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::string("cannot rename the temporary file onto it: ") + std::strerror(errno);
    std::remove(temporary.c_str());
    fail(path, reason);
  }
}

}  // namespace partfeed::cli
