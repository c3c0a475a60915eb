#pragma once
// For tests that need a file system of their own (a full or read-only one): a child
// process enters a private mount namespace, where its mounts are seen by it alone and
// vanish with it.
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <fstream>

namespace segwave::test {

/// Makes the calling process's mounts private: as root, a new mount namespace; otherwise a
/// new user namespace as well, with the caller mapped to root in it (where the system
/// allows unprivileged user namespaces). Returns false (errno set) if neither is possible.
/// Call it in a child process only: the process keeps the namespace.
inline bool enter_private_mount_namespace() {
  const uid_t uid = ::getuid();
  const gid_t gid = ::getgid();
  bool ok = ::unshare(CLONE_NEWNS) == 0;
  if (!ok && uid != 0 && ::unshare(CLONE_NEWUSER | CLONE_NEWNS) == 0) {
    std::ofstream("/proc/self/setgroups") << "deny";
    std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
    std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
    ok = true;
  }
  return ok && ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
}

}  // namespace segwave::test
