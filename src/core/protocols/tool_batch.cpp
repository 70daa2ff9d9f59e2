#include "protocols/tool_batch.hpp"

#include <stdlib.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace regolith::tool_batch {

namespace fs = std::filesystem;

std::string make_folder(const std::string& tool_name, std::string* error) {
  const char* tmpenv = std::getenv("TMPDIR");
  const std::string templ = std::string(tmpenv && *tmpenv ? tmpenv : "/tmp") + "/" + tool_name + "_batch_XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) {
    *error = std::string("batch: cannot create a temporary folder: ") + std::strerror(errno);
    return {};
  }
  return std::string(buf.data());
}

void remove_folder(const std::string& dir) {
  if (std::getenv("REGOLITH_KEEP_BATCH_FILES")) return;
  std::error_code ec;
  fs::remove_all(dir, ec);
}

bool write_config(const std::string& path, const std::string& yaml, std::string* error) {
  std::ofstream f(path);
  f << yaml;
  f.close();
  if (f) return true;
  *error = "batch: cannot write " + path;
  return false;
}

std::string describe_failure(std::size_t run, const std::string& tool_name, const ProcessOutcome& o,
                             const std::string& read_error) {
  std::string why = "run " + std::to_string(run) + ": " + tool_name + " " + o.describe();
  if (!read_error.empty()) why += ": " + read_error;
  const std::string t = o.stderr_end(1500);
  if (!t.empty()) why += "\nstderr: " + t;
  return why;
}

std::string describe_failure(std::size_t run, const std::string& tool_name, const campaign::RunReport& rep,
                             const std::string& read_error) {
  std::string why = "run " + std::to_string(run) + ": " + tool_name + " " +
                    (rep.reason.empty() ? rep.outcome.describe() : rep.reason);
  if (!read_error.empty()) why += ": " + read_error;
  const std::string t = rep.outcome.stderr_end(1500);
  if (!t.empty()) why += "\nstderr: " + t;
  return why;
}

std::string slurm_phase(const std::string& state) {
  std::string p = "slurm_";
  for (char ch : state) p += char(std::tolower(static_cast<unsigned char>(ch)));
  return p;
}

std::string stopped_message(const std::string& tool_name, const campaign::CampaignResult& r) {
  std::string m = tool_name + " campaign stopped: " + std::to_string(r.accepted()) + " of " +
                  std::to_string(r.runs.size()) + " runs accepted";
  if (r.temporary) return m + " (in a temporary folder, now removed: give a campaign folder to keep them)";
  m += " in " + r.dir;
  const auto miss = r.missing();
  std::string ids;
  for (std::size_t k = 0; k < miss.size() && k < 8; ++k) ids += (k ? ", " : "") + miss[k];
  if (miss.size() > 8) ids += ", ...";
  return m + " (missing: " + ids + "); resume it (--resume) to run only those";
}

bool file_exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string not_found(const ToolBatchSpec& spec) {
  std::string where;
  for (const auto& s : spec.searched) where += (where.empty() ? "" : ", ") + s;
  return spec.tool_name + " executable not found (looked at: " + where + "); set REGOLITH_BIN_DIR";
}

}  // namespace regolith::tool_batch
