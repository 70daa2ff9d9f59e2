#pragma once
// Runs a batch of protocol configurations, each in a process of its own (the protocol's command-
// line tool, e.g. regolith_aor), as one campaign (campaign/campaign.hpp): the configurations are
// validated here (a bad one gets its error and no process), the valid ones become the campaign's
// runs (ids run_000, run_001, ... by configuration index) and are run by the campaign's back end
// - local processes, at most max_processes at once (the default), or a Slurm job array - with
// `TOOL CONFIG --result-file FILE --progress-lines --quiet [extra args]`; their accepted result
// files are read back. A run that fails says which run, how the tool ended and the tail of its
// stderr; a run killed by a signal (or by the scheduler) is re-run up to
// campaign.max_attempts times first.
// Campaign folder: spec.campaign.dir empty and local: a temporary folder, removed afterwards
// unless REGOLITH_KEEP_BATCH_FILES is set. Otherwise the batch gets the sub-folder
// <dir>/<tool_name>_<campaign hash> (on Slurm without a dir: in slurm.shared_dir), so that the
// several batches of one calibration (design runs, confirmation) each have theirs and a resumed
// calibration finds each batch's accepted results again. A stopped campaign throws
// campaign::Stopped; a folder that cannot be used throws std::runtime_error; an exception thrown
// by progress propagates (the children are killed first).
#include <cstddef>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"
#include "protocols/process_batch.hpp"

namespace regolith {

struct ToolBatchSpec {
  std::string tool_name;                // e.g. "regolith_aor": messages and the folder's name
  std::string tool;                     // the executable's path; empty: not found
  std::vector<std::string> searched;    // where it was looked for (for the not-found message)
  std::vector<std::string> extra_args;  // after the common arguments
  int max_processes = 1;                // local back end (wins over campaign.max_processes)
  campaign::CampaignOptions campaign;   // back end, folder, resume, retries, Slurm settings
  campaign::EventFn on_event;           // optional: every campaign event (states, retries, ...)
};

namespace tool_batch {
// A new temporary folder for tool_name's batch; empty with *error set when it cannot be made.
std::string make_folder(const std::string& tool_name, std::string* error);
void remove_folder(const std::string& dir);  // unless REGOLITH_KEEP_BATCH_FILES is set
bool write_config(const std::string& path, const std::string& yaml, std::string* error);
// "run I: TOOL <how it ended>[: read_error]\nstderr: <tail>"
std::string describe_failure(std::size_t run, const std::string& tool_name, const ProcessOutcome& o,
                             const std::string& read_error);
// The same from a campaign's report: its reason (how the last attempt ended, how many attempts).
std::string describe_failure(std::size_t run, const std::string& tool_name, const campaign::RunReport& rep,
                             const std::string& read_error);
// "slurm_" + the state in lower case
std::string slurm_phase(const std::string& state);
// "TOOL campaign stopped: A of N runs accepted in DIR (missing: run_003, ...); resume it ..."
std::string stopped_message(const std::string& tool_name, const campaign::CampaignResult& r);
bool file_exists(const std::string& path);
std::string not_found(const ToolBatchSpec& spec);
}  // namespace tool_batch

// Config: validate() (throws naming the key) and to_yaml(); Result: ok and error fields.
// parse(line, progress) reads one --progress-lines line; read(path) reads a result file (throws).
// Slurm's task states reach progress too, as a Progress whose phase is "slurm_<state>" (lower
// case: slurm_pending, slurm_running, ...) and whose other fields are their defaults.
template <class Result, class Config, class Progress>
std::vector<Result> run_tool_batch(const std::vector<Config>& configs, const ToolBatchSpec& spec,
                                   bool (*parse)(const std::string&, Progress&),
                                   const std::function<void(std::size_t, const Progress&)>& progress,
                                   Result (*read)(const std::string&)) {
  std::vector<Result> results(configs.size());
  if (configs.empty()) return results;
  auto fail_all = [&](const std::string& why) {
    for (auto& r : results) r.error = why;
    return results;
  };
  if (spec.tool.empty()) return fail_all(tool_batch::not_found(spec));
  campaign::Campaign c;
  c.name = spec.tool_name;
  c.tool = spec.tool;
  c.tool_args = {"--progress-lines", "--quiet"};
  c.tool_args.insert(c.tool_args.end(), spec.extra_args.begin(), spec.extra_args.end());
  c.check_result = [read](const std::string& path) { (void)read(path); };
  std::vector<std::size_t> run_config;  // campaign run -> configuration index
  for (std::size_t i = 0; i < configs.size(); ++i) {
    try {
      configs[i].validate();
    } catch (const std::exception& e) {
      results[i].error = e.what();
      continue;
    }
    char id[32];
    std::snprintf(id, sizeof id, "run_%03zu", i);
    c.runs.push_back({id, configs[i].to_yaml()});
    run_config.push_back(i);
  }
  if (c.runs.empty()) return results;
  campaign::CampaignOptions opt = spec.campaign;
  opt.max_processes = spec.max_processes;
  if (!opt.dir.empty()) opt.dir += "/" + spec.tool_name + "_" + c.hash();
  auto on_event = [&](const campaign::Event& e) {
    if (spec.on_event) spec.on_event(e);
    if (!progress) return;
    Progress p;
    if (e.kind == campaign::Event::Kind::Line) {
      if (parse(e.text, p)) progress(run_config[e.run], p);
    } else if (e.kind == campaign::Event::Kind::State) {
      p.phase = tool_batch::slurm_phase(e.text);
      progress(run_config[e.run], p);
    }
  };
  // Throws for a folder it cannot use (another campaign's, this one's without resume) and passes
  // on what progress throws (a cancelled request), after killing the children.
  const campaign::CampaignResult cr = campaign::run_campaign(c, opt, on_event);
  if (cr.stopped) {
    if (cr.temporary) tool_batch::remove_folder(cr.dir);
    throw campaign::Stopped(tool_batch::stopped_message(spec.tool_name, cr));
  }
  for (std::size_t k = 0; k < c.runs.size(); ++k) {
    const std::size_t i = run_config[k];
    const campaign::RunReport& rep = cr.runs[k];
    Result r;
    if (!rep.result_file.empty()) {
      try {
        r = read(rep.result_file);
      } catch (const std::exception& e) {
        r.error = e.what();
      }
    }
    if (!rep.accepted) {
      r.ok = false;
      r.error = tool_batch::describe_failure(i, spec.tool_name, rep, r.error);
    }
    results[i] = std::move(r);
  }
  if (cr.temporary) tool_batch::remove_folder(cr.dir);
  return results;
}

}  // namespace regolith
