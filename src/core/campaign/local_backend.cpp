// The local back end: attempts as child processes of this one (the process pool of
// protocols/process_batch), in rounds: round k runs the k-th attempt of every run that still
// needs one, so that a killed worker's run is simply in the next round.
#include <filesystem>
#include <system_error>

#include "campaign/campaign.hpp"

namespace regolith::campaign {

void LocalBackend::run(const Campaign& c, const std::string& dir, const std::vector<std::size_t>& todo,
                       const AttemptDoneFn& done, const EventFn& on_event) {
  namespace fs = std::filesystem;
  auto stopped = [this]() { return o_.stop && o_.stop->load(); };
  std::vector<std::size_t> round = todo;
  for (int attempt = 1; !round.empty() && !stopped(); ++attempt) {
    std::vector<ProcessJob> jobs;
    std::vector<std::string> files;
    for (std::size_t i : round) {
      const Run& r = c.runs[i];
      const std::string rf = attempt_file(dir, r.id, "a" + std::to_string(attempt));
      std::error_code ec;
      fs::remove(rf, ec);  // a file of an earlier campaign's attempt is not this attempt's answer
      ProcessJob j;
      j.argv = {c.tool, dir + "/configs/" + r.id + ".yaml", "--result-file", rf};
      j.argv.insert(j.argv.end(), c.tool_args.begin(), c.tool_args.end());
      jobs.push_back(std::move(j));
      files.push_back(rf);
    }
    ProcessBatchOptions opt;
    opt.max_processes = o_.max_processes;
    opt.tail_bytes = 8192;
    opt.timeout_s = o_.run_timeout_s;
    opt.die_with_parent = true;
    opt.should_stop = stopped;
    opt.on_start = [&](std::size_t job, long pid) {
      if (!on_event) return;
      Event e;
      e.kind = Event::Kind::Started;
      e.run = round[job];
      e.attempt = attempt;
      e.id = pid;
      on_event(e);
    };
    auto on_line = [&](std::size_t job, const std::string& line) {
      if (!on_event) return;
      Event e;
      e.kind = Event::Kind::Line;
      e.run = round[job];
      e.attempt = attempt;
      e.text = line;
      on_event(e);
    };
    std::vector<std::size_t> next;
    // each attempt is judged (and its result accepted) as soon as it ends, not when the round does
    opt.on_exit = [&](std::size_t k, const ProcessOutcome& o) {
      Attempt a;
      a.outcome = o;
      a.result_file = files[k];
      a.retryable = o.started && (o.signal != 0 || o.timed_out);
      a.reason = o.describe();
      if (done(round[k], attempt, a)) next.push_back(round[k]);
    };
    run_process_batch(jobs, opt, on_line);  // stopped jobs come back without on_exit: resume runs them
    round.swap(next);
  }
}

}  // namespace regolith::campaign
