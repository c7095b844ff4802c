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

namespace {

// Run first in the child: it dies with this process (PR_SET_PDEATHSIG), so a killed `rummage` leaves no plotting
// process behind writing figures; if the parent is already gone, it stops at once.
std::string Preamble() {
  return "import ctypes as _c, os as _o, signal as _s\n"
         "_c.CDLL(None).prctl(1, _s.SIGKILL)\n"
         "if _o.getppid() != " + std::to_string(::getpid()) + ":\n    raise SystemExit(1)\n";
}

// The last non-empty line of a process's error output (a Python traceback ends with the exception).
std::string LastLine(const std::string& text) {
  size_t end = text.find_last_not_of(" \n\r\t");
  if (end == std::string::npos) return "";
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

}  // namespace

void RunPythonScript(const std::string& name, const std::string& body, const std::vector<std::string>& args) {
  const std::string script = Preamble() + body;
  int pipe_fds[2], err_fds[2];
  if (::pipe(pipe_fds) != 0) throw InputError("python3", name, std::string("cannot create pipe: ") + std::strerror(errno));
  if (::pipe(err_fds) != 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw InputError("python3", name, std::string("cannot create pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_adddup2(&actions, err_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, err_fds[0]);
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
  ::close(err_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[1]);
    ::close(err_fds[0]);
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
  // Python reads the whole script before it runs it, so its error output can be read after the script is written.
  std::string errors;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(err_fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (errors.size() < (size_t{1} << 20)) errors.append(buffer, static_cast<size_t>(n));
  }
  ::close(err_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string last = LastLine(errors);
    if (last.find("ModuleNotFoundError") != std::string::npos) {
      throw InputError("python3", name, last + " (run scripts/install-deps.sh for python3-matplotlib and numpy)");
    }
    throw InputError("python3", name, "plot script failed: " + (last.empty() ? std::string("no message") : last));
  }
  const ssize_t shown = ::write(STDERR_FILENO, errors.data(), errors.size());  // the script's warnings
  (void)shown;
}

}  // namespace rummage
