// The Slurm back end: the runs as one job array (sbatch --array, one array task = one run, the
// array index = the run's index), its state from squeue (and sacct, or scontrol where the
// cluster keeps no accounting database), its progress from the attempts' stdout files in the
// shared campaign folder. Array tasks that end without a result for a scheduler's reason are
// resubmitted together as soon as a poll sees them end.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "campaign/campaign.hpp"
#include "io/atomic_file.hpp"

namespace regolith::campaign {

namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string find_command(const SlurmSettings& s, const std::string& name) {
  if (!s.bin_dir.empty()) return s.bin_dir + "/" + name;
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(ss, d, ':'))
    if (!d.empty() && is_executable_file(d + "/" + name)) return d + "/" + name;
  return "/usr/bin/" + name;
}

struct CommandOutput {
  bool ok = false;
  std::string out, what;
};

CommandOutput run_command(const SlurmSettings& s, const std::string& name, const std::vector<std::string>& args) {
  ProcessJob j;
  j.argv = {find_command(s, name)};
  j.argv.insert(j.argv.end(), args.begin(), args.end());
  std::string out;
  const ProcessOutcome o = run_process(j, 120, [&](std::size_t, const std::string& line) { out += line + "\n"; });
  CommandOutput r;
  r.ok = o.success();
  r.out = out;
  if (!r.ok) r.what = name + " " + o.describe() + (o.stderr_end(400).empty() ? "" : ": " + o.stderr_end(400));
  return r;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::string read_all(const std::string& path, bool* ok = nullptr) {
  std::ifstream f(path, std::ios::binary);
  if (ok) *ok = bool(f);
  std::ostringstream s;
  if (f) s << f.rdbuf();
  return s.str();
}

std::string read_tail(const std::string& path, std::size_t max_bytes) {
  const std::string t = read_all(path);
  return t.size() > max_bytes ? t.substr(t.size() - max_bytes) : t;
}

// State of one array task after it left the queue: "STATE|EXITCODE" from sacct, else from
// scontrol (kept MinJobAge seconds after the end), else empty.
std::pair<std::string, std::string> finished_state(const SlurmSettings& s, const std::string& task) {
  const CommandOutput a = run_command(s, "sacct", {"-n", "-P", "-X", "-j", task, "-o", "State,ExitCode"});
  if (a.ok) {
    const std::string line = trim(a.out.substr(0, a.out.find('\n')));
    const auto bar = line.find('|');
    if (bar != std::string::npos && bar > 0) {
      const std::string state = line.substr(0, bar);  // "CANCELLED by 0" -> CANCELLED
      return {state.substr(0, state.find(' ')), line.substr(bar + 1)};
    }
  }
  const CommandOutput b = run_command(s, "scontrol", {"-o", "show", "job", task});
  if (b.ok) {
    auto field = [&](const std::string& key) {
      const auto p = b.out.find(" " + key + "=");
      if (p == std::string::npos) return std::string();
      const auto v = p + key.size() + 2;
      return b.out.substr(v, b.out.find_first_of(" \n", v) - v);
    };
    return {field("JobState"), field("ExitCode")};
  }
  return {};
}

struct Task {
  std::size_t run = 0;
  int attempt = 1;
  std::string job;                // array job id
  std::string state;              // last squeue state seen
  std::size_t out_offset = 0;     // how much of its stdout file has been read
  std::string partial;            // stdout bytes after the last newline
  double gone_at = -1;            // when it left the queue without an exit file (s, steady clock)
};

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string SlurmBackend::job_script(const Campaign& c, const std::string& dir) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# One array task = one run of the campaign in this folder: the task's index is the run's line\n"
       "# in ids.txt (from 0). The tool writes its result file atomically; the exit status goes\n"
       "# beside it so that the runner can tell the tool's own failure from a killed task.\n"
       "set -u\n"
    << "dir=" << shell_quote(dir) << "\n"
    << "id=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$dir/slurm/ids.txt\")\n"
       "tag=${SLURM_ARRAY_JOB_ID}\n"
       "[ -n \"$id\" ] || { echo \"no run for array index $SLURM_ARRAY_TASK_ID\" >&2; exit 99; }\n"
       "rm -f \"$dir/attempts/$id.$tag.yaml\" \"$dir/attempts/$id.$tag.exit\"\n"
    << shell_quote(c.tool) << " \"$dir/configs/$id.yaml\" --result-file \"$dir/attempts/$id.$tag.yaml\"";
  for (const auto& a : c.tool_args) s << " " << shell_quote(a);
  s << " >\"$dir/logs/$id.$tag.out\" 2>\"$dir/logs/$id.$tag.err\"\n"
       "rc=$?\n"
       "echo $rc >\"$dir/attempts/$id.$tag.exit.part\" && mv -f \"$dir/attempts/$id.$tag.exit.part\" "
       "\"$dir/attempts/$id.$tag.exit\"\n"
       "exit $rc\n";
  return s.str();
}

void SlurmBackend::run(const Campaign& c, const std::string& dir, const std::vector<std::size_t>& todo,
                       const AttemptDoneFn& done, const EventFn& on_event) {
  const SlurmSettings& st = o_.slurm;
  const std::string job_name = "regolith-" + c.name + "-" + c.hash().substr(0, 8);
  {
    std::string ids;
    for (const auto& r : c.runs) ids += r.id + "\n";
    ids.pop_back();
    write_file_atomically(dir + "/slurm/ids.txt", ids, "campaign ids");
    write_file_atomically(dir + "/slurm/job.sh", job_script(c, dir), "campaign job script");
    ::chmod((dir + "/slurm/job.sh").c_str(), 0755);
  }
  auto emit = [&](Event::Kind k, const Task& t, const std::string& text, long long id = 0) {
    if (!on_event) return;
    Event e;
    e.kind = k;
    e.run = t.run;
    e.attempt = t.attempt;
    e.text = text;
    e.id = id;
    on_event(e);
  };
  auto stopped = [this]() { return o_.stop && o_.stop->load(); };

  // ---- the queue: "JOB_INDEX" -> state, for this campaign's job name
  auto poll_queue = [&](std::map<std::string, std::string>& q) {
    const CommandOutput r = run_command(st, "squeue", {"-h", "-r", "--name=" + job_name, "-o", "%i %T"});
    if (!r.ok) return false;  // a controller that does not answer: try again at the next poll
    q.clear();
    std::istringstream in(r.out);
    std::string id, state;
    while (in >> id >> state) q[id] = state;
    return true;
  };

  std::vector<Task> flying;
  std::vector<Task> to_submit;
  // ---- resume: adopt this campaign's tasks still queued, or finished while nobody watched
  {
    std::map<std::size_t, std::string> last_job;
    std::ifstream f(dir + "/slurm/submissions.txt");
    std::string line;
    while (std::getline(f, line)) {
      std::istringstream in(line);
      std::string job, list;
      int attempt;
      if (!(in >> job >> attempt >> list)) continue;
      std::stringstream ls(list);
      std::string k;
      while (std::getline(ls, k, ',')) last_job[std::stoul(k)] = job;
    }
    std::map<std::string, std::string> q;
    if (!last_job.empty()) poll_queue(q);
    for (std::size_t i : todo) {
      Task t;
      t.run = i;
      const auto lj = last_job.find(i);
      const std::string exit_file =
          lj == last_job.end() ? "" : dir + "/attempts/" + c.runs[i].id + "." + lj->second + ".exit";
      if (lj != last_job.end() && (q.count(lj->second + "_" + std::to_string(i)) || fs::exists(exit_file))) {
        t.job = lj->second;
        emit(Event::Kind::Started, t, "adopted from an earlier runner", std::atoll(t.job.c_str()));
        flying.push_back(t);
      } else {
        to_submit.push_back(t);
      }
    }
  }

  auto submit = [&]() {
    if (to_submit.empty()) return;
    std::string list;
    for (const Task& t : to_submit) list += (list.empty() ? "" : ",") + std::to_string(t.run);
    std::vector<std::string> args = {"--parsable", "--job-name=" + job_name, "--array=" + list +
                                         (st.max_concurrent > 0 ? "%" + std::to_string(st.max_concurrent) : ""),
                                     "--cpus-per-task=" + std::to_string(st.cpus_per_run), "--chdir=" + dir,
                                     "--output=" + dir + "/logs/slurm_%A_%a.out", "--export=ALL"};
    if (!st.partition.empty()) args.push_back("--partition=" + st.partition);
    if (!st.account.empty()) args.push_back("--account=" + st.account);
    if (!st.time_limit.empty()) args.push_back("--time=" + st.time_limit);
    args.insert(args.end(), st.sbatch_args.begin(), st.sbatch_args.end());
    args.push_back(dir + "/slurm/job.sh");
    const CommandOutput r = run_command(st, "sbatch", args);
    const std::string job = trim(r.out.substr(0, r.out.find(';')));
    if (!r.ok || job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error("campaign " + c.name + ": sbatch refused the job array: " +
                               (r.ok ? "unexpected answer '" + trim(r.out) + "'" : r.what));
    std::ofstream(dir + "/slurm/submissions.txt", std::ios::app)
        << job << " " << to_submit.front().attempt << " " << list << "\n";
    for (Task& t : to_submit) {
      t.job = job;
      t.state.clear();
      t.out_offset = 0;
      t.partial.clear();
      t.gone_at = -1;
      emit(Event::Kind::Started, t, "submitted as " + job + "_" + std::to_string(t.run), std::atoll(job.c_str()));
      flying.push_back(t);
    }
    to_submit.clear();
  };

  auto read_progress = [&](Task& t, bool final) {
    const std::string path = dir + "/logs/" + c.runs[t.run].id + "." + t.job + ".out";
    std::ifstream f(path, std::ios::binary);
    if (!f) return;
    f.seekg(std::streamoff(t.out_offset));
    std::ostringstream s;
    s << f.rdbuf();
    const std::string got = s.str();
    t.out_offset += got.size();
    t.partial += got;
    std::size_t p;
    while ((p = t.partial.find('\n')) != std::string::npos) {
      emit(Event::Kind::Line, t, t.partial.substr(0, p));
      t.partial.erase(0, p + 1);
    }
    if (final && !t.partial.empty()) {
      emit(Event::Kind::Line, t, t.partial);
      t.partial.clear();
    }
  };

  // Returns true when t's attempt is over (done was called).
  auto finish = [&](Task& t) {
    const std::string id = c.runs[t.run].id;
    const std::string task = t.job + "_" + std::to_string(t.run);
    bool have_exit = false;
    const std::string exit_text = trim(read_all(dir + "/attempts/" + id + "." + t.job + ".exit", &have_exit));
    Attempt a;
    a.result_file = dir + "/attempts/" + id + "." + t.job + ".yaml";
    a.outcome.started = true;
    a.outcome.stdout_tail = "";
    a.outcome.stderr_tail = read_tail(dir + "/logs/" + id + "." + t.job + ".err", 8192);
    if (have_exit && !exit_text.empty() && exit_text.find_first_not_of("0123456789") == std::string::npos) {
      const int rc = std::atoi(exit_text.c_str());
      if (rc >= 128) {  // the shell's way of saying the tool died of signal rc - 128
        a.outcome.signal = rc - 128;
        a.retryable = true;
      } else {
        a.outcome.exit_code = rc;
        a.outcome.signal = 0;
      }
      a.reason = a.outcome.describe() + " (Slurm task " + task + ")";
    } else {
      const auto [state, code] = finished_state(st, task);
      const bool clean = state.empty() || state == "COMPLETED";
      if (clean && st.result_grace_s > 0) {
        // the job says it ended well but its exit file is not visible yet (shared file system)
        if (t.gone_at < 0) t.gone_at = now_s();
        if (now_s() - t.gone_at < st.result_grace_s) return false;
      }
      const auto colon = code.find(':');
      if (colon != std::string::npos) a.outcome.signal = std::atoi(code.c_str() + colon + 1);
      a.outcome.exit_code = -1;
      a.retryable = true;
      a.reason = "Slurm task " + task + " ended " + (state.empty() ? "with no record" : state) +
                 (code.empty() ? "" : " (exit code " + code + ")") + " without an exit status";
    }
    read_progress(t, true);
    if (done(t.run, t.attempt, a)) {
      Task n;
      n.run = t.run;
      n.attempt = t.attempt + 1;
      to_submit.push_back(n);
    }
    return true;
  };

  auto poll_once = [&](std::map<std::string, std::string>& queue) {
    if (!poll_queue(queue)) return;
    std::vector<Task> still;
    for (Task& t : flying) {
      const auto q = queue.find(t.job + "_" + std::to_string(t.run));
      if (q != queue.end()) {
        if (q->second != t.state) {
          t.state = q->second;
          emit(Event::Kind::State, t, t.state);
        }
        read_progress(t, false);
        still.push_back(t);
      } else if (!finish(t)) {
        still.push_back(t);
      }
    }
    flying.swap(still);
    submit();
  };
  auto cancel_flying = [&]() {
    std::set<std::string> jobs;
    for (const Task& t : flying) jobs.insert(t.job);
    std::vector<std::string> args(jobs.begin(), jobs.end());
    if (!args.empty()) run_command(st, "scancel", args);
  };
  try {
    submit();
  } catch (...) {
    cancel_flying();
    throw;
  }
  std::map<std::string, std::string> queue;
  while (!flying.empty() || !to_submit.empty()) {
    for (double waited = 0; waited < st.poll_interval_s && !stopped(); waited += 0.1)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (stopped()) {
      cancel_flying();
      return;
    }
    try {
      poll_once(queue);
    } catch (...) {
      // an event handler threw (a cancelled request) or sbatch refused a resubmission: the
      // campaign's jobs do not outlive this runner's interest in them
      cancel_flying();
      throw;
    }
  }
}

}  // namespace regolith::campaign
