// ffsim-ground --resume on an archive whose run_info is corrupt (issue 14): a clear error naming the key and
// the value and exit 1, before any participant is created (it used to end in std::terminate, std::stoul
// uncaught). Isolated like every test that starts a node, though this one stops before DDS.
#include <gtest/gtest.h>

#include <string>

#include "ground/archive/archive.hpp"
#include "tests/support/test_run.hpp"

namespace ffsim::ground {
namespace {

int resume_on(const std::string& session_value, std::string& output) {
  test::TempDir tmp("ffsim-ground-resume");
  const auto path = (tmp.path() / "a.db").string();
  {
    Archive a(path);
    RunInfo info;
    info.ground_session = 1;
    a.write_run_info(info);
    a.set_run_info("ground_session", session_value);
    a.commit();
  }
  int code = -1;
  output = test::shell(test::binary_dir() + "/bin/ffsim-ground --scenario " + test::source_dir() +
                           "/scenarios/demo.yaml --archive " + path + " --resume 2>&1",
                       code);
  return code;
}

TEST(GroundResume, CorruptGroundSessionIsAClearErrorAndExitOne) {
  for (const std::string bad : {"two", "4294967295", ""}) {
    std::string out;
    EXPECT_EQ(resume_on(bad, out), 1) << out;
    EXPECT_NE(out.find("run_info ground_session = '" + bad + "'"), std::string::npos) << out;
    EXPECT_EQ(out.find("terminate"), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace ffsim::ground
