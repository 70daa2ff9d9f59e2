#pragma once
// Runs a batch of protocol configurations, each in a process of its own (the protocol's command-
// line tool, e.g. regolith_aor), at most max_processes at once: the configurations are validated
// here (a bad one gets its error and no process), written to a temporary folder, run with
// `TOOL CONFIG --result-file FILE --progress-lines --quiet [extra args]`, and their result files
// read back. A run that fails says which run, how the tool ended and the tail of its stderr.
// The folder is removed afterwards unless REGOLITH_KEEP_BATCH_FILES is set.
#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "protocols/process_batch.hpp"

namespace regolith {

struct ToolBatchSpec {
  std::string tool_name;                // e.g. "regolith_aor": messages and the folder's name
  std::string tool;                     // the executable's path; empty: not found
  std::vector<std::string> searched;    // where it was looked for (for the not-found message)
  std::vector<std::string> extra_args;  // after the common arguments
  int max_processes = 1;
};

namespace tool_batch {
// A new temporary folder for tool_name's batch; empty with *error set when it cannot be made.
std::string make_folder(const std::string& tool_name, std::string* error);
void remove_folder(const std::string& dir);  // unless REGOLITH_KEEP_BATCH_FILES is set
bool write_config(const std::string& path, const std::string& yaml, std::string* error);
// "run I: TOOL <how it ended>[: read_error]\nstderr: <tail>"
std::string describe_failure(std::size_t run, const std::string& tool_name, const ProcessOutcome& o,
                             const std::string& read_error);
bool file_exists(const std::string& path);
std::string not_found(const ToolBatchSpec& spec);
}  // namespace tool_batch

// Config: validate() (throws naming the key) and to_yaml(); Result: ok and error fields.
// parse(line, progress) reads one --progress-lines line; read(path) reads a result file (throws).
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
  std::string error;
  const std::string tmp = tool_batch::make_folder(spec.tool_name, &error);
  if (tmp.empty()) return fail_all(error);
  std::vector<ProcessJob> jobs;
  std::vector<std::size_t> job_run;  // job -> configuration index
  for (std::size_t i = 0; i < configs.size(); ++i) {
    try {
      configs[i].validate();
    } catch (const std::exception& e) {
      results[i].error = e.what();
      continue;
    }
    const std::string cfg = tmp + "/run_" + std::to_string(i) + ".yaml";
    if (!tool_batch::write_config(cfg, configs[i].to_yaml(), &results[i].error)) continue;
    ProcessJob j;
    j.argv = {spec.tool, cfg, "--result-file", tmp + "/result_" + std::to_string(i) + ".yaml", "--progress-lines",
              "--quiet"};
    j.argv.insert(j.argv.end(), spec.extra_args.begin(), spec.extra_args.end());
    jobs.push_back(std::move(j));
    job_run.push_back(i);
  }
  ProcessBatchOptions opt;
  opt.max_processes = spec.max_processes;
  opt.tail_bytes = 8192;
  auto on_line = [&](std::size_t job, const std::string& line) {
    Progress p;
    if (progress && parse(line, p)) progress(job_run[job], p);
  };
  std::vector<ProcessOutcome> outcomes;
  try {
    outcomes = run_process_batch(jobs, opt, on_line);
  } catch (...) {
    tool_batch::remove_folder(tmp);
    throw;
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const std::size_t i = job_run[j];
    const ProcessOutcome& o = outcomes[j];
    const std::string rf = tmp + "/result_" + std::to_string(i) + ".yaml";
    Result r;
    bool have = false;
    if (o.started && tool_batch::file_exists(rf)) {
      try {
        r = read(rf);
        have = true;
      } catch (const std::exception& e) {
        r.error = e.what();
      }
    }
    if (!have || !o.success()) {
      r.ok = false;
      r.error = tool_batch::describe_failure(i, spec.tool_name, o, r.error);
    }
    results[i] = std::move(r);
  }
  tool_batch::remove_folder(tmp);
  return results;
}

}  // namespace regolith
