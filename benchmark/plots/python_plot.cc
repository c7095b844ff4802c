#include "benchmark/plots/python_plot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

extern char** environ;

namespace rummage {

void RunPythonScript(const std::string& name, const std::string& script, const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw InputError("python3", name, std::string("cannot create pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  // Debian's interpreter carries python3-matplotlib; a python3 earlier on PATH (pyenv, venv) may not.
  // RUMMAGE_PYTHON overrides both.
  std::string interpreter = "python3";
  if (const char* chosen = std::getenv("RUMMAGE_PYTHON"); chosen != nullptr && *chosen != '\0') {
    interpreter = chosen;
  } else if (::access("/usr/bin/python3", X_OK) == 0) {
    interpreter = "/usr/bin/python3";
  }
  std::vector<std::string> argv_strings = {interpreter, "-"};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, interpreter.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (spawned != 0) {
    ::close(pipe_fds[1]);
    throw InputError("python3", name, std::string("cannot run python3: ") + std::strerror(spawned));
  }
  // A plotting process that dies early must not kill us with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  size_t written = 0;
  while (written < script.size()) {
    const ssize_t n = ::write(pipe_fds[1], script.data() + written, script.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  ::close(pipe_fds[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw InputError("python3", name,
                     "plot script failed (is python3-matplotlib installed? run scripts/install-deps.sh)");
  }
}

}  // namespace rummage
