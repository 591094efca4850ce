#include "ground/console/detail/output.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cstring>

#include "base/error.hpp"

namespace ffsim::ground::console::detail {

namespace fs = std::filesystem;

std::ofstream open_output(const fs::path& path, const char* what) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(fmt::format("{}: cannot write {}: {}", what, path.string(), std::strerror(errno)));
  return out;
}

void close_output(std::ofstream& out, const fs::path& path, const char* what) {
  out.close();
  if (!out) throw RuntimeError(fmt::format("{}: writing {} failed", what, path.string()));
}

void make_dir(const std::string& dir, const char* what) {
  if (dir.empty()) throw InputError(fmt::format("{}: no output directory given", what));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError(fmt::format("{}: cannot create output directory {}: {}", what, dir,
                                 ec ? ec.message() : std::string("not a directory")));
  }
}

}  // namespace ffsim::ground::console::detail
