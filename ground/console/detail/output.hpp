#pragma once
// Output files and folders of the console's exports (ground/console only): failures to create them are the
// user's bad path (InputError), failures while writing the environment's (RuntimeError); `what` names the
// command in the message ("export csv", "plot").
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ffsim::ground::console::detail {

std::ofstream open_output(const std::filesystem::path& path, const char* what);
void close_output(std::ofstream& out, const std::filesystem::path& path, const char* what);
void make_dir(const std::string& dir, const char* what);  // created when missing

inline bool contains(const std::vector<std::uint32_t>& ids, std::uint32_t id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace ffsim::ground::console::detail
