#pragma once
// What the tests that run ffsim's programs share: where the source and build trees are (FFSIM_SOURCE_DIR and
// FFSIM_BINARY_DIR, set by CTest: cmake/FfsimHelpers.cmake), a private temporary directory removed at the
// end even when the test fails, and `ffsim ARGS` run with its output captured.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace ffsim::test {

inline std::string source_dir() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  return d ? d : ".";
}
inline std::string binary_dir() {
  const char* d = std::getenv("FFSIM_BINARY_DIR");
  return d ? d : "build";
}

// A Fast DDS profile file the tests pass to every participant they start (`--qos`), from FFSIM_TEST_QOS; empty:
// ffsim's own. The tsan test preset sets tests/support/udp-loopback.xml (no shared memory: TSan cannot see
// inside libfastrtps's shared-memory transport).
inline std::string test_qos_file() {
  const char* f = std::getenv("FFSIM_TEST_QOS");
  return f ? f : "";
}

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ffsim-test") {
    std::string name = "/tmp/" + prefix + "-XXXXXX";
    path_ = ::mkdtemp(name.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs `<build>/bin/ffsim ARGS` through the shell, output captured in DIR/out.txt.
inline Outcome run_ffsim(const std::string& args, const std::filesystem::path& dir) {
  const auto log = dir / "out.txt";
  const std::string cmd = binary_dir() + "/bin/ffsim " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  o.output = ss.str();
  return o;
}

// A shell command's standard output (popen), its exit code in `code` (-1 when it did not exit).
inline std::string shell(const std::string& cmd, int& code) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// `<build>/bin/ffsim ARGS` started in the background (output in LOG); stopped with SIGTERM and reaped when
// destroyed if it still runs, so a failing test leaves no process behind.
class BackgroundFfsim {
 public:
  BackgroundFfsim(const std::vector<std::string>& args, const std::filesystem::path& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string exe = binary_dir() + "/bin/ffsim";
      std::vector<char*> argv{const_cast<char*>(exe.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      if (!std::freopen(log.c_str(), "w", stdout) || ::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) ::_exit(126);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~BackgroundFfsim() {
    if (pid_ > 0 && !code_) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  BackgroundFfsim(const BackgroundFfsim&) = delete;
  BackgroundFfsim& operator=(const BackgroundFfsim&) = delete;

  pid_t pid() const { return pid_; }
  // Its exit code (128 + signal when killed) once it has ended, or nothing after `timeout`.
  std::optional<int> wait(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!code_ && std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    return code_;
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> code_;
};

}  // namespace ffsim::test
