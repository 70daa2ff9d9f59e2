#pragma once
// Campaigns: a set of self-contained runs of one command-line tool (a configuration file in, a
// result file out), run by a back end - local child processes (the default) or a Slurm job
// array - in a campaign folder that keeps everything a stopped campaign needs to go on.
//
//   Campaign c;                          // what to run
//   c.name = "regolith_triaxial"; c.tool = find_triaxial_tool(); c.tool_args = {"--single", ...};
//   c.runs = {{"run_000", cfg0.to_yaml()}, ...};
//   c.check_result = [](const std::string& p) { read_triaxial_result_yaml(p); };  // throws if bad
//   CampaignOptions o;                   // how: backend local | slurm, folder, resume, retries
//   CampaignResult r = run_campaign(c, o, on_event);
//   r.runs[i].accepted -> r.runs[i].result_file is run i's complete, checked result
//
// The tool is run as `TOOL CONFIG --result-file FILE [tool_args]`; with `--progress-lines` in
// tool_args its stdout lines reach on_event as Line events on either back end.
//
// Campaign folder (CampaignOptions::dir):
//   campaign.yaml        manifest: name, tool, arguments, hash of the campaign, run ids + config hashes
//   configs/ID.yaml      each run's configuration
//   attempts/ID.TAG.yaml the result file one attempt of the tool wrote (TAG: a<attempt> locally,
//                        the Slurm array job id on Slurm), .exit beside it on Slurm (exit status)
//   results/ID.yaml      the accepted result: "# regolith campaign result: run=ID config_hash=H"
//                        + the tool's result file + "# end of result: body_hash=B" (written
//                        atomically, by the runner only)
//   logs/                stdout / stderr of attempts on Slurm; slurm/ the job script, ids.txt
//                        and submissions.txt (job id, attempt, array indices)
//
// Losing nothing:
//   - a result is accepted only when the tool exited 0, its file passes check_result, and the
//     accepted copy is written atomically with the run id, the configuration hash and a hash of
//     the body; on resume an accepted file is checked again (header, body hash, check_result)
//     and a garbled or foreign one is set aside (renamed .rejected) and the run re-run;
//   - an attempt killed by a signal, timed out, or ended by the scheduler (node failure, time
//     limit, preemption, cancellation, out of memory) is re-run, up to max_attempts in all, then
//     reported failed with its reason; an attempt that exits with a non-zero status of its own is
//     the tool's verdict (a deterministic failure) and is not re-run;
//   - resume (CampaignOptions::resume) takes the accepted results and runs only what is missing;
//     on Slurm it also adopts the campaign's jobs still in the queue and accepts results that
//     finished while no runner watched. The answer is the same bits: the accepted file holds the
//     tool's text unchanged.
//
// ROS-free, POSIX.
#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocols/process_batch.hpp"

namespace regolith::campaign {

struct Run {
  std::string id;           // [A-Za-z0-9_.-]+, unique in the campaign: names its files
  std::string config_text;  // the configuration file, written as configs/ID.yaml
};

struct Campaign {
  std::string name;                    // e.g. "regolith_aor": messages, Slurm job name
  std::string tool;                    // absolute path of the executable (every node must see it on Slurm)
  std::vector<std::string> tool_args;  // after CONFIG --result-file FILE
  std::vector<Run> runs;
  // Reads a result file the tool wrote and throws (any std::exception) unless it is complete.
  std::function<void(const std::string& path)> check_result;
  // FNV-1a 64 (hex) over name, tool arguments and every run's id and configuration (not the
  // tool's path: the same campaign on another machine's build is still the same campaign).
  std::string hash() const;
};

struct SlurmSettings {
  std::string partition;          // --partition (empty: the cluster's default)
  std::string account;            // --account (empty: the user's default)
  std::string time_limit;         // --time per run, e.g. "00:30:00" (empty: the partition's)
  int cpus_per_run = 1;           // --cpus-per-task
  int max_concurrent = 0;         // array throttle %N (0: no limit)
  std::string shared_dir;         // a folder every node sees; campaign folders go in it when dir is empty
  std::vector<std::string> sbatch_args;  // more sbatch options, e.g. --qos=long, --mem=2G
  double poll_interval_s = 2;     // squeue / sacct polling
  double result_grace_s = 30;     // how long a result file may lag behind a finished job (NFS)
  std::string bin_dir;            // where sbatch, squeue, sacct, scontrol, scancel are (empty: PATH)
};

struct CampaignOptions {
  std::string backend = "local";  // local | slurm
  std::string dir;                // campaign folder; empty: a temporary one, removed afterwards
                                  // (local), a folder in slurm.shared_dir (slurm)
  bool resume = false;            // dir may hold this campaign already: keep its accepted results
  int max_processes = 1;          // local: runs at once (< 1: the number of CPUs)
  int max_attempts = 3;           // per run, the first included
  double run_timeout_s = 0;       // local: per attempt (0: none); on Slurm use slurm.time_limit
  const std::atomic<bool>* stop = nullptr;  // set it to stop: running attempts are killed (local)
                                            // or cancelled (slurm, scancel); accepted results stay
  SlurmSettings slurm;
  // std::invalid_argument naming the field: backend, max_attempts, run_timeout_s,
  // slurm.cpus_per_run, slurm.max_concurrent, slurm.shared_dir (slurm without dir or shared_dir),
  // slurm.poll_interval_s.
  void validate() const;
};

struct Event {
  enum class Kind {
    Line,      // text: one stdout line of a running attempt
    Started,   // an attempt began (local: id = pid) or was submitted (slurm: id = array job id)
    State,     // slurm: text = the task's scheduler state (PENDING, RUNNING, ...)
    Retry,     // an attempt ended without a result and will be re-run; text: why
    Accepted,  // the run's result is accepted
    Failed,    // the run failed for good; text: why
    Resumed,   // the run's accepted result was kept from the folder
    Rejected,  // a result file was rejected; text: why
  };
  Kind kind = Kind::Line;
  std::size_t run = 0;  // index in Campaign::runs
  int attempt = 0;      // 1, 2, ...
  long long id = 0;     // pid or job id (Started)
  std::string text;
};
using EventFn = std::function<void(const Event&)>;

struct RunReport {
  bool accepted = false;
  bool resumed = false;          // accepted from an earlier campaign in the folder
  int attempts = 0;              // made by this call
  std::string result_file;       // accepted: results/ID.yaml; failed: the last attempt's file if any
  std::string reason;            // failed: why ("killed by signal 9 (Killed), 3 attempts", ...)
  ProcessOutcome outcome;        // the last attempt (on Slurm: exit status or signal, stderr tail)
};

struct CampaignResult {
  std::string dir;               // the campaign folder
  bool temporary = false;        // run_campaign made dir (CampaignOptions::dir empty, local): the caller removes it
  std::vector<std::string> run_ids;
  std::vector<RunReport> runs;   // in Campaign::runs order
  bool stopped = false;          // CampaignOptions::stop ended it early
  std::size_t accepted() const;
  std::vector<std::string> missing() const;  // ids of the runs without an accepted result
};

// What the batch runners throw when CampaignOptions::stop ended a campaign before its design was
// complete: the message names the folder and how many runs it holds.
struct Stopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Validates (std::invalid_argument naming the field: campaign.runs[i].id, campaign.tool, options),
// prepares the folder (std::runtime_error when it holds another campaign, or this one without
// resume) and runs what is missing. Never throws for a failed run. on_event is called on the
// calling thread.
CampaignResult run_campaign(const Campaign& campaign, const CampaignOptions& options, const EventFn& on_event = {});

// ---- back ends (run_campaign picks one by CampaignOptions::backend)
// What one finished attempt left: how it ended and where its result file is (may not exist).
struct Attempt {
  ProcessOutcome outcome;
  std::string result_file;
  bool retryable = false;  // ended by a signal, a timeout or the scheduler: worth another try
  std::string reason;      // how it ended, in words
};
// The runner's answer to a finished attempt: true = run it again.
using AttemptDoneFn = std::function<bool(std::size_t run, int attempt, const Attempt&)>;

class Backend {
 public:
  virtual ~Backend() = default;
  // Runs every run in todo (indices into campaign.runs; their configs are in dir/configs), calls
  // done for each finished attempt (attempts count from 1 in each call) and starts another when
  // done returns true. Returns when every run has a final attempt or the stop flag is set (then
  // it kills or cancels what runs, without calling done for those).
  virtual void run(const Campaign& campaign, const std::string& dir, const std::vector<std::size_t>& todo,
                   const AttemptDoneFn& done, const EventFn& on_event) = 0;
};

class LocalBackend : public Backend {
 public:
  explicit LocalBackend(const CampaignOptions& o) : o_(o) {}
  void run(const Campaign&, const std::string&, const std::vector<std::size_t>&, const AttemptDoneFn&,
           const EventFn&) override;

 private:
  CampaignOptions o_;
};

class SlurmBackend : public Backend {
 public:
  explicit SlurmBackend(const CampaignOptions& o) : o_(o) {}
  void run(const Campaign&, const std::string&, const std::vector<std::size_t>&, const AttemptDoneFn&,
           const EventFn&) override;
  // The job array script for dir (exposed for the documentation and tests).
  static std::string job_script(const Campaign& campaign, const std::string& dir);

 private:
  CampaignOptions o_;
};

// ---- helpers shared by the back ends and the batch runners
std::string fnv1a64_hex(const std::string& bytes);
std::string attempt_file(const std::string& dir, const std::string& id, const std::string& tag);

}  // namespace regolith::campaign
