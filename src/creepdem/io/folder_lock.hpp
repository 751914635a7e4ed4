#pragma once
// One run at a time in an output folder: a lock file holding the owner's process id and host,
// made atomically (O_EXCL) and removed when the run ends, however it ends short of a kill. A
// lock whose process no longer lives on this host is stale and taken over.
#include <filesystem>
#include <string>

namespace creepdem::io {

class FolderLock {
 public:
  static constexpr const char* run_lock_name = ".creepdem.lock";
  // Takes the lock of `folder` (which must exist); throws std::runtime_error naming the owner
  // if another live process holds it. `stale_note` receives a line when a stale lock was taken.
  // `name`: the lock file's name (a run's lock by default; a sweep claims runs with another).
  FolderLock(const std::filesystem::path& folder, std::string& stale_note, const char* name = run_lock_name);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static std::filesystem::path file_in(const std::filesystem::path& folder) { return folder / run_lock_name; }

 private:
  std::filesystem::path file_;
};

}  // namespace creepdem::io
