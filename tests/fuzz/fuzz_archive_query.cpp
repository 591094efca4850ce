// libFuzzer target: the console's query guard (ground/archive Archive::query on a read-only archive) on
// arbitrary SQL. A query either answers or is refused with InputError; whatever it is, the archive's contents
// (every table's digest) stay as they were: `ffsim console archive query` can never change a run's archive.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "base/error.hpp"
#include "ground/archive/archive.hpp"

namespace {
struct Fixture {
  std::string path;
  std::map<std::string, std::string> digests;
  std::unique_ptr<ffsim::ground::Archive> archive;
  Fixture() {
    path = (std::filesystem::temp_directory_path() /
            ("ffsim-fuzz-archive-" + std::to_string(::getpid()) + ".db"))
               .string();
    std::filesystem::remove(path);
    {
      ffsim::ground::Archive w(path);
      ffsim::ground::RunInfo info;
      info.scenario = "name: fuzz\n";
      w.write_run_info(info);
      ffsim::Housekeeping hk;
      for (std::uint64_t k = 0; k < 3; ++k) {
        hk.sc_id(2);
        hk.step(k);
        hk.t(static_cast<double>(k));
        hk.fuel_kg(5.0 - 0.1 * static_cast<double>(k));
        w.insert(hk);
      }
      w.insert(ffsim::ground::ArchiveEvent{1, 1.0, "ground", "chief_assigned", "fuzz"});
      w.commit();
    }
    archive = std::make_unique<ffsim::ground::Archive>(
        path, ffsim::ground::Archive::Options{ffsim::ground::Archive::Mode::read_only});
    digests = archive->digest_all();
  }
  ~Fixture() { std::filesystem::remove(path); }
};
Fixture& fixture() {
  static Fixture f;
  return f;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& f = fixture();
  const std::string sql(reinterpret_cast<const char*>(data), size);
  try {
    (void)f.archive->query(sql, 10);
  } catch (const ffsim::InputError&) {
    // refused, with its reason: the console prints it and exits 2
  } catch (const ffsim::RuntimeError&) {
    // an SQLite error at run time: the console prints it and exits 1
  }
  if (f.archive->digest_all() != f.digests) {
    std::fprintf(stderr, "fuzz_archive_query: the archive changed after: %s\n", sql.c_str());
    std::abort();
  }
  return 0;
}
