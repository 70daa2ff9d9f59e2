#pragma once
// The command-line side of campaigns, shared by the tools that run batches (regolith_aor,
// regolith_triaxial, ...): the back-end flags and a stop flag raised by SIGINT / SIGTERM.
//
//   --backend local|slurm      --campaign-dir DIR        --resume
//   --max-attempts N           --run-timeout S (local, per attempt)
//   --slurm-partition P        --slurm-account A         --slurm-time HH:MM:SS
//   --slurm-cpus N             --slurm-max-concurrent N  --slurm-shared-dir DIR
//   --slurm-sbatch-arg ARG (repeatable)                  --slurm-poll S
#include <atomic>
#include <string>

#include "campaign/campaign.hpp"

namespace regolith::campaign {

// When argv[i] is one of the flags above, reads it (and its value, advancing i) into o and
// returns true; std::invalid_argument naming the flag for a missing or bad value.
bool parse_campaign_flag(int argc, char** argv, int& i, CampaignOptions& o);
// The flags' usage text (one line each, indented by two blanks).
std::string campaign_flags_usage();
// Installs SIGINT and SIGTERM handlers that set the returned flag (a second signal ends the
// process the default way) and returns it: give it to CampaignOptions::stop.
const std::atomic<bool>* stop_on_signals();
// The exit status of a tool whose campaign was stopped (it can be resumed).
constexpr int kStoppedExitStatus = 4;

}  // namespace regolith::campaign
