#pragma once
// What the tests that run ffsim's programs share: where the source and build trees are (FFSIM_SOURCE_DIR and
// FFSIM_BINARY_DIR, set by CTest: cmake/FfsimHelpers.cmake), a private temporary directory removed at the
// end even when the test fails, and `ffsim ARGS` run with its output captured.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ffsim::test {

inline std::string source_dir() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  return d ? d : ".";
}
inline std::string binary_dir() {
  const char* d = std::getenv("FFSIM_BINARY_DIR");
  return d ? d : "build";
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

}  // namespace ffsim::test
