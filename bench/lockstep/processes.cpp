#include "bench/lockstep/processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/core.h>

#include "base/error.hpp"

namespace ffsim::bench {
namespace {

void close_fd(int& fd) {
  if (fd < 0) return;
  ::close(fd);
  fd = -1;
}

}  // namespace

Child spawn_child(const std::string& name, const std::vector<std::string>& argv, bool capture_stdout,
                  bool capture_stderr) {
  int out[2] = {-1, -1}, err[2] = {-1, -1};
  if (capture_stdout && ::pipe2(out, O_CLOEXEC) != 0)
    throw RuntimeError(fmt::format("pipe for {}: {}", name, std::strerror(errno)));
  if (capture_stderr && ::pipe2(err, O_CLOEXEC) != 0) {
    if (out[0] >= 0) ::close(out[0]), ::close(out[1]);
    throw RuntimeError(fmt::format("pipe for {}: {}", name, std::strerror(errno)));
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw RuntimeError(fmt::format("cannot start {}: {}", name, std::strerror(errno)));
  if (pid == 0) {
    if (capture_stdout) ::dup2(out[1], STDOUT_FILENO);
    if (capture_stderr) ::dup2(err[1], STDERR_FILENO);
    ::execv(args[0], args.data());
    std::fprintf(stderr, "ffsim-lockstep-bench: cannot exec %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  Child c;
  c.name = name;
  c.pid = pid;
  if (capture_stdout) {
    ::close(out[1]);
    c.out_fd = out[0];
  }
  if (capture_stderr) {
    ::close(err[1]);
    c.err_fd = err[0];
  }
  return c;
}

std::optional<double> process_cpu_s(pid_t pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string text;
  if (!in || !std::getline(in, text)) return std::nullopt;
  // Field 2 (comm) is in parentheses and may hold spaces: count fields from the last ')'.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(text.substr(close + 1));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // fields 3.. after comm
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  static const double ticks = static_cast<double>(::sysconf(_SC_CLK_TCK));
  return static_cast<double>(utime + stime) / ticks;
}

double children_cpu_s() {
  rusage ru{};
  ::getrusage(RUSAGE_CHILDREN, &ru);
  auto s = [](const timeval& tv) { return static_cast<double>(tv.tv_sec) + 1e-6 * tv.tv_usec; };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

int exit_code(const Child& child) {
  if (WIFEXITED(child.status)) return WEXITSTATUS(child.status);
  if (WIFSIGNALED(child.status)) return 128 + WTERMSIG(child.status);
  return -1;
}

std::vector<Line> read_lines(std::vector<Child>& children, std::chrono::milliseconds wait) {
  std::vector<pollfd> fds;
  std::vector<std::pair<std::size_t, bool>> owner;
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (children[i].out_fd >= 0) {
      fds.push_back({children[i].out_fd, POLLIN, 0});
      owner.emplace_back(i, true);
    }
    if (children[i].err_fd >= 0) {
      fds.push_back({children[i].err_fd, POLLIN, 0});
      owner.emplace_back(i, false);
    }
  }
  std::vector<Line> lines;
  if (fds.empty()) {
    std::this_thread::sleep_for(wait);
    return lines;
  }
  if (::poll(fds.data(), fds.size(), static_cast<int>(wait.count())) <= 0) return lines;
  const auto now = Clock::now();
  for (std::size_t j = 0; j < fds.size(); ++j) {
    if (!(fds[j].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    auto& child = children[owner[j].first];
    int& fd = owner[j].second ? child.out_fd : child.err_fd;
    auto& buf = owner[j].second ? child.out_rest : child.err_rest;
    char chunk[8192];
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got <= 0) {
      if (!buf.empty()) lines.push_back({owner[j].first, owner[j].second, buf, now});
      buf.clear();
      close_fd(fd);
      continue;
    }
    buf.append(chunk, static_cast<std::size_t>(got));
    std::size_t nl;
    while ((nl = buf.find('\n')) != std::string::npos) {
      lines.push_back({owner[j].first, owner[j].second, buf.substr(0, nl), now});
      buf.erase(0, nl + 1);
    }
  }
  return lines;
}

bool reap_exited(std::vector<Child>& children) {
  bool all = true;
  for (auto& c : children) {
    if (c.reaped) continue;
    if (::waitpid(c.pid, &c.status, WNOHANG) == c.pid) {
      c.reaped = true;
    } else {
      all = false;
    }
  }
  return all;
}

void stop_children(std::vector<Child>& children, std::chrono::milliseconds grace) {
  reap_exited(children);
  for (auto& c : children)
    if (!c.reaped) ::kill(c.pid, SIGTERM);
  const auto until = Clock::now() + grace;
  while (!reap_exited(children) && Clock::now() < until) {
    read_lines(children, std::chrono::milliseconds(20));  // keep their pipes drained while they stop
  }
  for (auto& c : children) {
    if (c.reaped) continue;
    ::kill(c.pid, SIGKILL);
    ::waitpid(c.pid, &c.status, 0);
    c.reaped = true;
  }
  for (auto& c : children) {
    close_fd(c.out_fd);
    close_fd(c.err_fd);
  }
}

Snapshot take_snapshot(std::uint64_t step, Clock::time_point at, const std::vector<pid_t>& pids) {
  Snapshot s;
  s.step = step;
  s.at = at;
  for (const pid_t pid : pids) s.cpu_s.push_back(process_cpu_s(pid));
  return s;
}

double Measurement::cpu_us_per_step_per_process() const {
  if (window_steps == 0 || cpu_s.empty()) return 0.0;
  double sum = 0.0;
  for (const double c : cpu_s) sum += c;
  return 1e6 * sum / (static_cast<double>(window_steps) * static_cast<double>(cpu_s.size()));
}

void fill_window(Measurement& m, const Snapshot& a, const Snapshot& b) {
  m.window_steps = b.step - a.step;
  m.window_wall_s = std::chrono::duration<double>(b.at - a.at).count();
  m.cpu_s.assign(m.names.size(), 0.0);
  m.cpu_complete = true;
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    if (i < a.cpu_s.size() && i < b.cpu_s.size() && a.cpu_s[i] && b.cpu_s[i]) {
      m.cpu_s[i] = *b.cpu_s[i] - *a.cpu_s[i];
    } else {
      m.cpu_complete = false;
    }
  }
}

TempDir::TempDir(const std::string& prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = fmt::format("{}/{}-XXXXXX", base && *base ? base : "/tmp", prefix);
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw RuntimeError(fmt::format("mkdtemp {}: {}", tmpl, std::strerror(errno)));
  path_ = tmpl;
}

TempDir::~TempDir() {
  if (keep_) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace ffsim::bench
