#include "sim/io/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

extern char** environ;

namespace rubble::sim {

Status runProcessPool(const std::vector<PoolTask>& tasks, int slots,
                      const std::function<void(const PoolEvent&)>& onEvent,
                      const std::atomic<bool>* stop) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool forwarded = false;
  auto stopping = [&] { return stop && *stop; };
  while ((next < tasks.size() && !stopping()) || !running.empty()) {
    if (stopping() && !forwarded) {
      // The tasks have their own process groups: no signal to the pool reaches them but this.
      for (const auto& [pid, id] : running) kill(pid, SIGINT);
      forwarded = true;
    }
    while (next < tasks.size() && !stopping() && static_cast<int>(running.size()) < slots) {
      const PoolTask& t = tasks[next++];
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      posix_spawn_file_actions_addopen(&fa, 1, t.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      posix_spawn_file_actions_adddup2(&fa, 1, 2);
      posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
      std::vector<char*> argv;
      for (const std::string& a : t.argv) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      // Each task in its own process group: a terminal's Ctrl-C reaches only the pool, which
      // passes one SIGINT on (rubble's runs treat a second signal as "exit at once").
      posix_spawnattr_t attr;
      posix_spawnattr_init(&attr);
      posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
      posix_spawnattr_setpgroup(&attr, 0);
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), environ);
      posix_spawnattr_destroy(&attr);
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) {
        // Let the started ones finish before reporting: none is left behind.
        for (auto& [p, id] : running) {
          int st = 0;
          waitpid(p, &st, 0);
        }
        return Error{"cannot start '" + t.argv[0] + "': " + std::strerror(rc)};
      }
      running[pid] = t.id;
      onEvent({false, t.id, 0});
    }
    // Polled, not blocking: a signal handler's flag must be seen while every task still runs
    // (waitpid is restarted after a handler, so a blocking wait would only return at an exit).
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      usleep(50000);
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      return Error{std::string("waitpid: ") + std::strerror(errno)};
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status)
                                       : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    const std::size_t id = it->second;
    running.erase(it);
    onEvent({true, id, code});
  }
  return okStatus();
}

}  // namespace rubble::sim
