#pragma once
// Running gnuplot (5.x; Debian's gnuplot-nox) as a child process on a script file: no shell, the script's
// output captured in a log file beside it, the exit status checked.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ffsim::ground::console {

// The first executable `name` on PATH (or `name` itself when it contains a '/' and is executable).
std::optional<std::filesystem::path> find_on_path(std::string_view name);

// Runs `gnuplot script` (the script names its files by absolute path), stdout and stderr to script + ".log".
// Throws RuntimeError when gnuplot cannot be started or exits non-zero (the message quotes the end of its
// log).
void run_gnuplot(const std::string& gnuplot, const std::filesystem::path& script);

// A gnuplot single-quoted string literal (a quote inside is doubled).
std::string gnuplot_quote(std::string_view text);

// A private temporary directory, removed with everything in it on destruction unless keep() was called.
class TempDir {
 public:
  explicit TempDir(std::string_view prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
};

}  // namespace ffsim::ground::console
