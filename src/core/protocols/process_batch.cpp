#include "protocols/process_batch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace regolith {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void append_tail(std::string& tail, const char* data, std::size_t n, std::size_t limit) {
  tail.append(data, n);
  if (tail.size() > limit) tail.erase(0, tail.size() - limit);
}

// What the child reports through the status pipe when it cannot exec.
struct ChildFailure {
  int stage;  // 0: chdir, 1: execve, 2: dup2
  int err;
};

struct Stream {
  int fd = -1;
  std::string partial;  // bytes after the last newline
};

struct Running {
  std::size_t job = 0;
  pid_t pid = -1;
  Stream out, err;
  Clock::time_point start;
  bool reaped = false;
  bool term_sent = false;
  Clock::time_point term_time;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::vector<std::string> build_environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) env.emplace_back(*e);
  for (const auto& kv : extra) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("process.env: '" + kv + "' is not NAME=VALUE");
    const std::string prefix = kv.substr(0, eq + 1);
    env.erase(std::remove_if(env.begin(), env.end(),
                             [&](const std::string& s) { return s.compare(0, prefix.size(), prefix) == 0; }),
              env.end());
    env.push_back(kv);
  }
  return env;
}

// Starts one job; fills `r` (pipes, pid) and returns true, or fills `o` with the reason and
// returns false.
bool start_job(const ProcessJob& job, std::size_t index, Running& r, ProcessOutcome& o, bool die_with_parent) {
  if (job.argv.empty() || job.argv[0].empty()) {
    o.error = "empty command line";
    return false;
  }
  const std::vector<std::string> env = build_environment(job.env);
  std::vector<char*> argv, envp;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  int out[2] = {-1, -1}, err[2] = {-1, -1}, st[2] = {-1, -1};
  auto fail = [&](const std::string& what) {
    o.error = what + ": " + std::strerror(errno);
    for (int* p : {out, err, st}) { close_fd(p[0]); close_fd(p[1]); }
    return false;
  };
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0 || ::pipe2(st, O_CLOEXEC) != 0)
    return fail("pipe");
  const int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    if (devnull >= 0) ::close(devnull);
    return fail("fork");
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls from here to execve.
    ChildFailure f{2, 0};
    if (die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    }
    if (devnull >= 0) ::dup2(devnull, 0);
    if (::dup2(out[1], 1) < 0 || ::dup2(err[1], 2) < 0) {
      f.err = errno;
      (void)!::write(st[1], &f, sizeof f);
      ::_exit(127);
    }
    if (!job.working_dir.empty() && ::chdir(job.working_dir.c_str()) != 0) {
      f = {0, errno};
      (void)!::write(st[1], &f, sizeof f);
      ::_exit(127);
    }
    ::execve(argv[0], argv.data(), envp.data());
    f = {1, errno};
    (void)!::write(st[1], &f, sizeof f);
    ::_exit(127);
  }
  if (devnull >= 0) ::close(devnull);
  close_fd(out[1]);
  close_fd(err[1]);
  close_fd(st[1]);
  ChildFailure f{-1, 0};
  ssize_t got;
  do got = ::read(st[0], &f, sizeof f);
  while (got < 0 && errno == EINTR);
  close_fd(st[0]);
  if (got == ssize_t(sizeof f)) {
    int status;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    close_fd(out[0]);
    close_fd(err[0]);
    const char* stage = f.stage == 0 ? "chdir " : f.stage == 1 ? "exec " : "dup2 ";
    o.error = std::string(stage) + (f.stage == 0 ? job.working_dir : job.argv[0]) + ": " +
              std::strerror(f.err);
    return false;
  }
  ::fcntl(out[0], F_SETFL, ::fcntl(out[0], F_GETFL) | O_NONBLOCK);
  ::fcntl(err[0], F_SETFL, ::fcntl(err[0], F_GETFL) | O_NONBLOCK);
  r.job = index;
  r.pid = pid;
  r.out.fd = out[0];
  r.err.fd = err[0];
  r.start = Clock::now();
  o.started = true;
  return true;
}

// Reads what is available; emits complete lines. Closes the stream at EOF (flushing a last
// partial line).
void drain(Stream& s, std::size_t job, std::string& tail, std::size_t limit, const ProcessLineFn& fn) {
  if (s.fd < 0) return;
  char buf[8192];
  for (;;) {
    const ssize_t n = ::read(s.fd, buf, sizeof buf);
    if (n > 0) {
      append_tail(tail, buf, std::size_t(n), limit);
      s.partial.append(buf, std::size_t(n));
      std::size_t pos;
      while ((pos = s.partial.find('\n')) != std::string::npos) {
        std::string line = s.partial.substr(0, pos);
        s.partial.erase(0, pos + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (fn) fn(job, line);
      }
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    // EOF or a read error: the stream is over.
    close_fd(s.fd);
    if (!s.partial.empty()) {
      std::string line;
      line.swap(s.partial);
      if (fn) fn(job, line);
    }
    return;
  }
}

void record_status(int status, ProcessOutcome& o) {
  if (WIFEXITED(status)) {
    o.exit_code = WEXITSTATUS(status);
    o.signal = 0;
  } else if (WIFSIGNALED(status)) {
    o.signal = WTERMSIG(status);
    o.exit_code = -1;
  }
}

}  // namespace

std::string ProcessOutcome::stderr_end(std::size_t max_chars) const {
  const auto a = stderr_tail.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  std::string t = stderr_tail.substr(a, stderr_tail.find_last_not_of(" \t\r\n") - a + 1);
  if (t.size() > max_chars) t = "..." + t.substr(t.size() - max_chars);
  return t;
}

std::string ProcessOutcome::describe() const {
  if (!started) return "not started: " + error;
  std::string s;
  if (signal != 0) {
    const char* name = ::strsignal(signal);
    s = "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : "");
  } else {
    s = "exit code " + std::to_string(exit_code);
  }
  if (timed_out) s += ", timed out";
  if (stopped) s += ", stopped";
  return s;
}

std::vector<ProcessOutcome> run_process_batch(const std::vector<ProcessJob>& jobs,
                                              const ProcessBatchOptions& options,
                                              const ProcessLineFn& on_stdout_line,
                                              const ProcessLineFn& on_stderr_line) {
  std::vector<ProcessOutcome> outcomes(jobs.size());
  if (jobs.empty()) return outcomes;
  int max_p = options.max_processes;
  if (max_p < 1) max_p = int(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  const std::size_t limit = std::max<std::size_t>(options.tail_bytes, 1);
  std::vector<Running> running;
  std::size_t next = 0;

  auto kill_all = [&]() {
    for (auto& r : running) {
      if (!r.reaped) {
        ::kill(r.pid, SIGKILL);
        int status;
        while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
        }
      }
      close_fd(r.out.fd);
      close_fd(r.err.fd);
    }
    running.clear();
  };

  try {
    while (next < jobs.size() || !running.empty()) {
      if (options.should_stop && options.should_stop()) {
        for (auto& r : running)
          if (!r.reaped) {
            outcomes[r.job].stopped = true;
            outcomes[r.job].wall_time = seconds_since(r.start);
          }
        kill_all();
        for (; next < jobs.size(); ++next) {
          outcomes[next].stopped = true;
          outcomes[next].error = "stopped before it started";
        }
        break;
      }
      while (next < jobs.size() && int(running.size()) < max_p) {
        Running r;
        const auto t0 = Clock::now();
        if (start_job(jobs[next], next, r, outcomes[next], options.die_with_parent)) {
          running.push_back(std::move(r));
          if (options.on_start) options.on_start(next, long(running.back().pid));
        } else {
          outcomes[next].wall_time = seconds_since(t0);
          if (options.on_exit) options.on_exit(next, outcomes[next]);
        }
        ++next;
      }
      if (running.empty()) continue;

      std::vector<pollfd> fds;
      for (const auto& r : running) {
        if (r.out.fd >= 0) fds.push_back({r.out.fd, POLLIN, 0});
        if (r.err.fd >= 0) fds.push_back({r.err.fd, POLLIN, 0});
      }
      if (!fds.empty()) {
        const int rc = ::poll(fds.data(), nfds_t(fds.size()), 50);
        if (rc < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      } else {
        ::usleep(20000);  // pipes closed, waiting for the exit
      }
      for (auto& r : running) {
        ProcessOutcome& o = outcomes[r.job];
        drain(r.out, r.job, o.stdout_tail, limit, on_stdout_line);
        drain(r.err, r.job, o.stderr_tail, limit, on_stderr_line);
        if (!r.reaped) {
          int status = 0;
          const pid_t w = ::waitpid(r.pid, &status, WNOHANG);
          if (w == r.pid) {
            r.reaped = true;
            record_status(status, o);
            o.wall_time = seconds_since(r.start);
          } else if (options.timeout_s > 0 && seconds_since(r.start) > options.timeout_s) {
            if (!r.term_sent) {
              ::kill(r.pid, SIGTERM);
              r.term_sent = true;
              r.term_time = Clock::now();
              o.timed_out = true;
            } else if (seconds_since(r.term_time) > 2.0) {
              ::kill(r.pid, SIGKILL);
            }
          }
        }
        if (r.reaped) {
          // Exited: what is buffered in the pipes is there to read now. A grandchild that still
          // holds a pipe open does not keep the job alive.
          drain(r.out, r.job, o.stdout_tail, limit, on_stdout_line);
          drain(r.err, r.job, o.stderr_tail, limit, on_stderr_line);
          for (Stream* s : {&r.out, &r.err}) {
            if (s->fd >= 0) {
              close_fd(s->fd);
              if (!s->partial.empty()) {
                const ProcessLineFn& fn = s == &r.out ? on_stdout_line : on_stderr_line;
                std::string line;
                line.swap(s->partial);
                if (fn) fn(r.job, line);
              }
            }
          }
        }
      }
      if (options.on_exit)
        for (const auto& r : running)
          if (r.reaped && r.out.fd < 0 && r.err.fd < 0) options.on_exit(r.job, outcomes[r.job]);
      running.erase(std::remove_if(running.begin(), running.end(),
                                   [](const Running& r) { return r.reaped && r.out.fd < 0 && r.err.fd < 0; }),
                    running.end());
    }
  } catch (...) {
    kill_all();
    throw;
  }
  return outcomes;
}

ProcessOutcome run_process(const ProcessJob& job, double timeout_s, const ProcessLineFn& on_stdout_line) {
  ProcessBatchOptions o;
  o.max_processes = 1;
  o.timeout_s = timeout_s;
  return run_process_batch({job}, o, on_stdout_line).front();
}

std::string current_executable_path() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  return std::string(buf, std::size_t(n));
}

bool is_executable_file(const std::string& path) {
  struct stat st;
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return false;
  return S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace regolith
