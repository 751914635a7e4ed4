#include "creepdem/io/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace creepdem::io {
namespace {

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof(name) - 1) == 0 ? std::string(name) : std::string("?");
}

// The lock's owner as its file states it: "pid host".
struct Owner {
  long pid = 0;
  std::string host;
};

Owner read_owner(const std::filesystem::path& file) {
  Owner owner;
  std::ifstream(file) >> owner.pid >> owner.host;
  return owner;
}

bool alive_here(const Owner& owner) {
  if (owner.host != host_name()) return true;  // another machine's process: not ours to judge
  return owner.pid > 0 && (kill(static_cast<pid_t>(owner.pid), 0) == 0 || errno == EPERM);
}

bool create_exclusively(const std::filesystem::path& file) {
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw std::runtime_error(fmt::format("cannot create the lock file '{}'", file.string()));
  }
  const std::string owner = fmt::format("{} {}\n", static_cast<long>(getpid()), host_name());
  const bool written = write(fd, owner.data(), owner.size()) == static_cast<ssize_t>(owner.size());
  close(fd);
  if (!written) throw std::runtime_error(fmt::format("cannot write the lock file '{}'", file.string()));
  return true;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder, std::string& stale_note, const char* name)
    : file_(folder / name) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (create_exclusively(file_)) return;
    const Owner owner = read_owner(file_);
    if (alive_here(owner))
      throw std::runtime_error(fmt::format(
          "'{}' is in use by another creepdem run (process {} on {}, its lock file {}): wait for it to end or give "
          "another --out; if no such run exists, remove the lock file",
          folder.string(), owner.pid, owner.host, file_.string()));
    stale_note = fmt::format("note: took over the lock of process {}, which no longer runs (it was killed or "
                             "crashed in this folder)\n",
                             owner.pid);
    std::error_code ignored;
    std::filesystem::remove(file_, ignored);
  }
  throw std::runtime_error(fmt::format("cannot take the lock '{}': another process keeps making it", file_.string()));
}

FolderLock::~FolderLock() {
  std::error_code ignored;
  std::filesystem::remove(file_, ignored);
}

}  // namespace creepdem::io
