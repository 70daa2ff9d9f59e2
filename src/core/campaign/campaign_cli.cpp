#include "campaign/campaign_cli.hpp"

#include <signal.h>

#include <cstdlib>
#include <stdexcept>

namespace regolith::campaign {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int sig) {
  g_stop.store(true);
  ::signal(sig, SIG_DFL);  // a second one ends the process
}

int to_int(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || !end || *end || x < -1000000 || x > 1000000)
    throw std::invalid_argument(flag + ": '" + v + "' is not an integer");
  return int(x);
}

double to_double(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || !end || *end) throw std::invalid_argument(flag + ": '" + v + "' is not a number");
  return x;
}

}  // namespace

bool parse_campaign_flag(int argc, char** argv, int& i, CampaignOptions& o) {
  const std::string a = argv[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
    return argv[++i];
  };
  if (a == "--backend") {
    o.backend = value();
    if (o.backend != "local" && o.backend != "slurm")
      throw std::invalid_argument("--backend: '" + o.backend + "' is not one of local, slurm");
  } else if (a == "--campaign-dir") o.dir = value();
  else if (a == "--resume") o.resume = true;
  else if (a == "--max-attempts") o.max_attempts = to_int(a, value());
  else if (a == "--run-timeout") o.run_timeout_s = to_double(a, value());
  else if (a == "--slurm-partition") o.slurm.partition = value();
  else if (a == "--slurm-account") o.slurm.account = value();
  else if (a == "--slurm-time") o.slurm.time_limit = value();
  else if (a == "--slurm-cpus") o.slurm.cpus_per_run = to_int(a, value());
  else if (a == "--slurm-max-concurrent") o.slurm.max_concurrent = to_int(a, value());
  else if (a == "--slurm-shared-dir") o.slurm.shared_dir = value();
  else if (a == "--slurm-sbatch-arg") o.slurm.sbatch_args.push_back(value());
  else if (a == "--slurm-poll") o.slurm.poll_interval_s = to_double(a, value());
  else return false;
  return true;
}

std::string campaign_flags_usage() {
  return "  --backend local|slurm     where the runs go (default local: child processes)\n"
         "  --campaign-dir DIR        keep the runs' configs and accepted results in DIR (resumable)\n"
         "  --resume                  DIR holds this campaign: keep its accepted results, run the rest\n"
         "  --max-attempts N          per run, a killed / timed-out / preempted attempt is re-run (default 3)\n"
         "  --run-timeout S           local: seconds per attempt (default none)\n"
         "  --slurm-partition P  --slurm-account A  --slurm-time HH:MM:SS  --slurm-cpus N\n"
         "  --slurm-max-concurrent N  --slurm-shared-dir DIR  --slurm-sbatch-arg ARG  --slurm-poll S\n";
}

const std::atomic<bool>* stop_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  return &g_stop;
}

}  // namespace regolith::campaign
