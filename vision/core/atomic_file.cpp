#include "vision/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sv::vision {
namespace {

std::string Describe(const std::filesystem::path& path, const std::string& what) {
  return path.string() + ": " + what;
}

Error WriteError(const std::filesystem::path& path, const std::string& why) {
  return CodedError(ErrorCode::kCannotWrite, Describe(path, why), {path.string(), why});
}

Error ReadError(const std::filesystem::path& path, const std::string& why) {
  return CodedError(ErrorCode::kCannotRead, Describe(path, why), {path.string(), why});
}

}  // namespace

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return WriteError(path, std::filesystem::exists(dir, ec) ? dir.string() + " is not a folder"
                                                             : "folder " + dir.string() + " does not exist");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return WriteError(path, std::string("cannot create a file: ") + std::strerror(errno));

  auto fail = [&](const char* stage) -> Status {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmpl.c_str());
    return WriteError(path, std::string(stage) + ": " + why);
  };
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("cannot write");
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("cannot flush to disk");
  // mkstemp creates 0600; a saved calibration should be readable like any other file.
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    ::unlink(tmpl.c_str());
    return WriteError(path, std::string("cannot close: ") + std::strerror(errno));
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmpl.c_str());
    return WriteError(path, "cannot replace: " + why);
  }
  // The rename itself lasts through a power loss only once the folder is flushed too. Best effort:
  // the file is already in place, and a folder that cannot be opened for reading still took it.
  if (const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
  return Ok();
}

Result<std::string> ReadWholeFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return CodedError(ErrorCode::kNoSuchFile, Describe(path, "no such file"), {path.string()});
  if (std::filesystem::is_directory(path, ec))
    return CodedError(ErrorCode::kIsAFolder, Describe(path, "is a folder, not a file"), {path.string()});
  std::ifstream in(path, std::ios::binary);
  if (!in) return ReadError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return ReadError(path, "read error");
  return ss.str();
}

}  // namespace sv::vision
