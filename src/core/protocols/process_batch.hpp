#pragma once
// A small POSIX process pool: runs command lines as child processes (fork + execve, no shell),
// at most max_processes at once, and streams their stdout/stderr line by line to callbacks on the
// calling thread. Each child's stdout and stderr are pipes read with poll(); the last tail_bytes
// of each are kept for error reports. A child that cannot be started (missing or non-executable
// file) is reported through a close-on-exec status pipe, not as a mysterious exit code 127.
//
// ROS-free, Linux/POSIX only (uses /proc/self/exe for current_executable_path()).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace regolith {

struct ProcessJob {
  std::vector<std::string> argv;  // argv[0] is the executable path (no PATH search)
  std::vector<std::string> env;   // NAME=VALUE added to (or replacing in) the inherited environment
  std::string working_dir;        // empty = the parent's
};

struct ProcessOutcome {
  bool started = false;     // the executable was exec'd
  int exit_code = -1;       // when it exited normally
  int signal = 0;           // terminating signal, 0 when it exited
  bool timed_out = false;   // killed because it ran past ProcessBatchOptions::timeout_s
  std::string error;        // why it could not be started
  bool stopped = false;     // killed (or never started) because ProcessBatchOptions::should_stop said so
  std::string stdout_tail;  // last tail_bytes of stdout
  std::string stderr_tail;  // last tail_bytes of stderr
  double wall_time = 0;     // s from start to exit
  bool success() const { return started && signal == 0 && exit_code == 0; }
  std::string describe() const;  // "exit code 2", "killed by signal 9 (Killed)", "not started: ..."
  // The end of stderr_tail, blanks trimmed, at most max_chars (a cut is marked "..."): for messages.
  std::string stderr_end(std::size_t max_chars) const;
};

struct ProcessBatchOptions {
  int max_processes = 1;         // < 1: the number of online CPUs
  std::size_t tail_bytes = 4096;
  double timeout_s = 0;          // per job; 0 = none. On timeout: SIGTERM, then SIGKILL after 2 s
  // Polled about every 50 ms; when it returns true every running child is killed (SIGKILL) and
  // reaped, jobs not yet started are not started, and all of them come back with stopped = true.
  std::function<bool()> should_stop;
  // The children get SIGKILL when this process dies (prctl PR_SET_PDEATHSIG), so that a killed
  // campaign leaves no orphan simulations writing into its folder.
  bool die_with_parent = false;
  // Called with (job index, process id) once a child has been exec'd.
  std::function<void(std::size_t job, long pid)> on_start;
  // Called with (job index, its outcome) as soon as a job is over (exited and its pipes read to
  // the end, or failed to start); not for stopped jobs.
  std::function<void(std::size_t job, const ProcessOutcome&)> on_exit;
};

// Called with (job index, line without the newline). A callback that throws makes the pool kill
// (SIGKILL) and reap every running child before the exception propagates.
using ProcessLineFn = std::function<void(std::size_t job, const std::string& line)>;

// Runs every job; outcomes in job order. Jobs start in index order as slots become free.
std::vector<ProcessOutcome> run_process_batch(const std::vector<ProcessJob>& jobs,
                                              const ProcessBatchOptions& options = {},
                                              const ProcessLineFn& on_stdout_line = {},
                                              const ProcessLineFn& on_stderr_line = {});

// One job, synchronously (a batch of one).
ProcessOutcome run_process(const ProcessJob& job, double timeout_s = 0,
                           const ProcessLineFn& on_stdout_line = {});

// Absolute path of the running executable (readlink /proc/self/exe); empty if unavailable.
std::string current_executable_path();
// True when path names a regular file this process may execute.
bool is_executable_file(const std::string& path);

}  // namespace regolith
