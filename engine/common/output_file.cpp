#include "engine/common/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace jumpsweep {

namespace {

std::string Reason(int err) { return std::strerror(err); }

}  // namespace

void CheckOutputPath(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // absent (or unreachable: the write will say)
  if (!S_ISREG(st.st_mode)) {
    throw OutputPathError("cannot write " + what + " '" + path +
                          "': it is not a regular file (a FIFO or a device would block or never "
                          "keep it; a directory cannot be replaced)");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text, const std::string& what) {
  CheckOutputPath(path, what);
  // Replace the file a symbolic link names, not the link.
  std::error_code ec;
  std::filesystem::path target(path);
  if (std::filesystem::is_symlink(target, ec)) {
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
  const std::string tmp = target.string() + ".tmp-" + std::to_string(::getpid());
  const auto fail = [&](const std::string& step, int err) {
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + what + " '" + path + "': " + step + ": " + Reason(err) +
                      " (nothing was replaced)");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    const std::string msg = "cannot write " + what + " '" + path + "': " + Reason(err);
    if (err == ENOENT || err == ENOTDIR) throw OutputPathError(msg);  // no such folder: the path given
    throw OutputError(msg);  // no permission, read-only, no space: the storage
  }
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail("wrote " + std::to_string(done) + " of " + std::to_string(text.size()) + " bytes", err);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail("close", errno);  // NFS and quotas report late
  if (::rename(tmp.c_str(), target.c_str()) != 0) fail("rename", errno);
}

void CreateOutputDirectory(const std::string& dir, const std::string& what) {
  std::error_code ec;
  // The folder or the first parent that exists must be a folder.
  for (std::filesystem::path p(dir); !p.empty(); p = p.parent_path()) {
    if (std::filesystem::exists(p, ec)) {
      if (!std::filesystem::is_directory(p, ec)) {
        throw OutputPathError("cannot write " + what + " into '" + dir + "': '" + p.string() +
                              "' is not a directory");
      }
      break;
    }
    if (p == p.parent_path()) break;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create " + what + " folder '" + dir + "': " + ec.message());
}

}  // namespace jumpsweep
