// ProjectLock: flock()-based lock files with a per-process registry (see project_lock.h).
#include "io/project_lock.h"

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/file_access.h"

namespace lodestone {

namespace fs = std::filesystem;

struct ProjectLock::Held {
  int fd = -1;
  fs::path path;
  std::string key;
  ~Held();
};

namespace {

// Recursive: a handle released while acquire() holds the mutex (unwinding) must not deadlock.
std::recursive_mutex registry_mutex;
// Lock files this process holds, by absolute path; weak so the last handle's release unlocks.
std::map<std::string, std::weak_ptr<ProjectLock::Held>>& registry() {
  static std::map<std::string, std::weak_ptr<ProjectLock::Held>> held;
  return held;
}

[[noreturn]] void in_use(const fs::path& project, const std::string& who) {
  throw ProjectInUseError(display_path(project) + ": is open in " + who + "; close it there first");
}

}  // namespace

ProjectLock::Held::~Held() {
  {
    std::lock_guard<std::recursive_mutex> guard(registry_mutex);
    auto it = registry().find(key);
    if (it != registry().end() && it->second.expired()) registry().erase(it);
  }
  std::error_code ec;
  fs::remove(path, ec);  // unlinked while still held: an opener racing with us re-checks the inode
  ::close(fd);
}

ProjectLock ProjectLock::acquire(const fs::path& project, Scope scope) {
  fs::path lock_path = fs::absolute(project);
  lock_path += "-lock";
  const std::string key = lock_path.lexically_normal().string();
  std::lock_guard<std::recursive_mutex> guard(registry_mutex);
  if (auto it = registry().find(key); it != registry().end()) {
    if (std::shared_ptr<Held> held = it->second.lock()) {
      if (scope == Scope::Exclusive) in_use(project, "this Lodestone window");
      return ProjectLock(std::move(held));
    }
  }
  for (int attempt = 0; attempt < 5; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw IoError(IoError::Kind::Write, display_path(project) + ": cannot create the lock file " +
                                              display_path(lock_path) + " (" + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
      in_use(project, "another Lodestone window" + (pid.empty() ? std::string() : " (process " + pid + ")"));
    }
    // The previous owner may have unlinked the file between our open() and flock(): then we hold a
    // lock nobody else can see, so start again on the new file.
    struct stat held_stat {}, now_stat {};
    if (::fstat(fd, &held_stat) == 0 && ::stat(lock_path.c_str(), &now_stat) == 0 &&
        held_stat.st_ino == now_stat.st_ino && held_stat.st_dev == now_stat.st_dev) {
      const std::string pid = std::to_string(::getpid());
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
        // The PID only improves the message; the lock itself is held.
      }
      auto held = std::make_shared<Held>();
      held->fd = fd;
      held->path = lock_path;
      held->key = key;
      registry()[key] = held;
      return ProjectLock(std::move(held));
    }
    ::close(fd);
  }
  throw IoError(IoError::Kind::Write, display_path(project) + ": cannot take the lock file " + display_path(lock_path));
}

ProjectLock::ProjectLock(std::shared_ptr<Held> held) : held_(std::move(held)) {}
ProjectLock::ProjectLock(ProjectLock&&) noexcept = default;
ProjectLock& ProjectLock::operator=(ProjectLock&&) noexcept = default;
ProjectLock::~ProjectLock() = default;

}  // namespace lodestone
