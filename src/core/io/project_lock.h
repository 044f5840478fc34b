// The one-writer rule of project files: "<project>-lock" beside the file, held with flock() while a
// project is open. The kernel drops a flock when its process dies, so a crashed Lodestone never
// leaves a stale lock (the leftover file is simply locked again by the next opener); the file holds
// the owner's PID for the message. A separate file, because SQLite's own POSIX locks on the project
// are dropped whenever any descriptor of it is closed in the process.
#pragma once

#include <filesystem>
#include <memory>

#include "io/io_error.h"

namespace lodestone {

// The project is open in another process (another Lodestone window, the CLI), or, for Exclusive,
// anywhere at all.
class ProjectInUseError : public IoError {
 public:
  explicit ProjectInUseError(const std::string& message) : IoError(Kind::Write, message) {}
};

class ProjectLock {
 public:
  enum class Scope {
    // Refused when another process holds the project; shared by the handles of this process (one
    // window's models may read the file their project model writes, in WAL that is safe).
    Process,
    // Refused when anyone holds it, this process included: replacing the file (save_project)
    // would leave an open connection writing to a deleted file.
    Exclusive,
  };
  // Throws ProjectInUseError when held, IoError Write when the lock file cannot be made.
  static ProjectLock acquire(const std::filesystem::path& project, Scope scope = Scope::Process);

  ProjectLock(ProjectLock&&) noexcept;
  ProjectLock& operator=(ProjectLock&&) noexcept;
  ~ProjectLock();

  struct Held;  // one flock per lock file and process, shared by its handles

 private:
  explicit ProjectLock(std::shared_ptr<Held> held);
  std::shared_ptr<Held> held_;
};

}  // namespace lodestone
