// The campaign runner: folder and manifest, acceptance of results, resume, retries; the back ends
// (local_backend.cpp, slurm_backend.cpp) only run attempts.
#include "campaign/campaign.hpp"

#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace regolith::campaign {

namespace fs = std::filesystem;

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string attempt_file(const std::string& dir, const std::string& id, const std::string& tag) {
  return dir + "/attempts/" + id + "." + tag + ".yaml";
}

std::string Campaign::hash() const {
  std::string s = "campaign\n" + name + "\n";
  for (const auto& a : tool_args) s += "arg " + a + "\n";
  for (const auto& r : runs) s += "run " + r.id + " " + fnv1a64_hex(r.config_text) + "\n";
  return fnv1a64_hex(s);
}

void CampaignOptions::validate() const {
  if (backend != "local" && backend != "slurm")
    throw std::invalid_argument("backend: '" + backend + "' is not one of local, slurm");
  if (max_attempts < 1) throw std::invalid_argument("max_attempts: must be at least 1 (" + std::to_string(max_attempts) + ")");
  if (!(run_timeout_s >= 0)) throw std::invalid_argument("run_timeout_s: must be >= 0");
  if (backend == "slurm") {
    if (slurm.cpus_per_run < 1) throw std::invalid_argument("slurm.cpus_per_run: must be at least 1");
    if (slurm.max_concurrent < 0) throw std::invalid_argument("slurm.max_concurrent: must be >= 0");
    if (!(slurm.poll_interval_s > 0)) throw std::invalid_argument("slurm.poll_interval_s: must be > 0");
    if (!(slurm.result_grace_s >= 0)) throw std::invalid_argument("slurm.result_grace_s: must be >= 0");
    if (dir.empty() && slurm.shared_dir.empty())
      throw std::invalid_argument("slurm.shared_dir: the slurm back end needs a folder every node sees "
                                  "(the campaign folder or slurm.shared_dir)");
  }
}

std::size_t CampaignResult::accepted() const {
  std::size_t n = 0;
  for (const auto& r : runs) n += r.accepted ? 1 : 0;
  return n;
}

std::vector<std::string> CampaignResult::missing() const {
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].accepted) ids.push_back(run_ids.at(i));
  return ids;
}

namespace {

const char* const kHeader = "# regolith campaign result: run=";
const char* const kTrailer = "# end of result: body_hash=";

bool valid_id(const std::string& id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (char ch : id)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) return false;
  return true;
}

bool read_text(const std::string& path, std::string& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  out = s.str();
  return bool(f) || f.eof();
}

std::string header_line(const std::string& id, const std::string& config_hash) {
  return std::string(kHeader) + id + " config_hash=" + config_hash;
}

// "" when path is run id's complete accepted result, else why not.
std::string check_accepted(const std::string& path, const std::string& id, const std::string& config_hash,
                           const Campaign& c) {
  std::string text;
  if (!read_text(path, text)) return "cannot read it";
  const std::string head = header_line(id, config_hash) + "\n";
  if (text.compare(0, head.size(), head) != 0) {
    const std::string first = text.substr(0, text.find('\n'));
    if (first.rfind(kHeader, 0) != 0) return "no campaign header (first line '" + first.substr(0, 80) + "')";
    return "it belongs to another run or configuration ('" + first + "', expected '" + head.substr(0, head.size() - 1) + "')";
  }
  if (text.empty() || text.back() != '\n') return "incomplete (no final newline)";
  const std::size_t last = text.rfind('\n', text.size() - 2);
  const std::string tail = text.substr(last + 1, text.size() - last - 2);
  if (last == std::string::npos || last + 1 < head.size() || tail.rfind(kTrailer, 0) != 0)
    return "incomplete (no end-of-result line)";
  const std::string body = text.substr(head.size(), last + 1 - head.size());
  const std::string want = tail.substr(std::strlen(kTrailer));
  if (fnv1a64_hex(body) != want) return "garbled (body hash " + fnv1a64_hex(body) + ", end line says " + want + ")";
  if (c.check_result) {
    try {
      c.check_result(path);
    } catch (const std::exception& e) {
      return std::string("its body does not read as a result: ") + e.what();
    }
  }
  return {};
}

std::string manifest_text(const Campaign& c, const CampaignOptions& o) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "campaign" << YAML::Value << c.name;
  e << YAML::Key << "hash" << YAML::Value << c.hash();
  e << YAML::Key << "tool" << YAML::Value << c.tool;
  e << YAML::Key << "tool_args" << YAML::Value << YAML::Flow << c.tool_args;
  e << YAML::Key << "backend" << YAML::Value << o.backend;
  e << YAML::Key << "max_attempts" << YAML::Value << o.max_attempts;
  e << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : c.runs)
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r.id << YAML::Key << "config_hash"
      << YAML::Value << fnv1a64_hex(r.config_text) << YAML::EndMap;
  e << YAML::EndSeq << YAML::EndMap;
  return e.c_str();
}

std::string make_temp_dir(const std::string& name) {
  const char* t = std::getenv("TMPDIR");
  const std::string templ = std::string(t && *t ? t : "/tmp") + "/" + name + "_campaign_XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data()))
    throw std::runtime_error(std::string("campaign: cannot create a temporary folder: ") + std::strerror(errno));
  return buf.data();
}

// Prepares dir for c: refuses a folder holding another campaign, or this one without resume.
void prepare_folder(const Campaign& c, const CampaignOptions& o, const std::string& dir) {
  std::error_code ec;
  for (const char* sub : {"configs", "results", "attempts", "logs", "slurm"}) {
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw std::runtime_error("campaign folder " + dir + ": cannot create " + sub + ": " + ec.message());
  }
  const std::string manifest = dir + "/campaign.yaml";
  if (fs::exists(manifest)) {
    std::string old_hash;
    try {
      const YAML::Node m = YAML::LoadFile(manifest);
      old_hash = m["hash"] ? m["hash"].as<std::string>() : "";
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(manifest + ": unreadable manifest (" + e.what() + "); use another folder");
    }
    if (old_hash != c.hash())
      throw std::runtime_error("campaign folder " + dir + " holds another campaign (manifest hash " + old_hash +
                               ", this campaign " + c.hash() + "); use another folder");
    if (!o.resume)
      throw std::runtime_error("campaign folder " + dir + " already holds this campaign; resume it (--resume) "
                               "or use another folder");
  }
  for (const auto& r : c.runs)
    write_file_atomically(dir + "/configs/" + r.id + ".yaml", r.config_text, "campaign configuration");
  write_file_atomically(manifest, manifest_text(c, o), "campaign manifest");
}

}  // namespace

CampaignResult run_campaign(const Campaign& c, const CampaignOptions& o, const EventFn& on_event) {
  o.validate();
  if (c.tool.empty()) throw std::invalid_argument("campaign.tool: empty (no executable to run)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const std::string& id = c.runs[i].id;
    if (!valid_id(id))
      throw std::invalid_argument("campaign.runs[" + std::to_string(i) + "].id: '" + id +
                                  "' is not a word of letters, digits, '_', '-', '.'");
    if (!seen.insert(id).second)
      throw std::invalid_argument("campaign.runs[" + std::to_string(i) + "].id: '" + id + "' repeated");
  }
  CampaignResult res;
  res.runs.resize(c.runs.size());
  for (const auto& r : c.runs) res.run_ids.push_back(r.id);
  if (c.runs.empty()) return res;
  if (!o.dir.empty()) res.dir = o.dir;
  else if (o.backend == "slurm") res.dir = o.slurm.shared_dir + "/" + c.name + "_" + c.hash();
  else {
    res.dir = make_temp_dir(c.name);
    res.temporary = true;
  }
  prepare_folder(c, o, res.dir);
  auto emit = [&](Event::Kind k, std::size_t run, int attempt, const std::string& text) {
    if (!on_event) return;
    Event e;
    e.kind = k;
    e.run = run;
    e.attempt = attempt;
    e.text = text;
    on_event(e);
  };

  // ---- what the folder already holds
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const std::string path = res.dir + "/results/" + c.runs[i].id + ".yaml";
    std::error_code ec;
    if (fs::exists(path, ec)) {
      const std::string why = check_accepted(path, c.runs[i].id, fnv1a64_hex(c.runs[i].config_text), c);
      if (why.empty()) {
        res.runs[i].accepted = res.runs[i].resumed = true;
        res.runs[i].result_file = path;
        emit(Event::Kind::Resumed, i, 0, path);
        continue;
      }
      fs::rename(path, path + ".rejected", ec);
      emit(Event::Kind::Rejected, i, 0, path + ": " + why);
    }
    todo.push_back(i);
  }
  if (todo.empty()) return res;

  // ---- acceptance of each finished attempt
  auto done = [&](std::size_t i, int attempt, const Attempt& a) -> bool {
    RunReport& rep = res.runs[i];
    const Run& run = c.runs[i];
    rep.attempts = attempt;
    rep.outcome = a.outcome;
    std::string reason = a.reason.empty() ? a.outcome.describe() : a.reason;
    bool retry = a.retryable;
    std::error_code ec;
    const bool have_file = !a.result_file.empty() && fs::exists(a.result_file, ec);
    if (a.outcome.success()) {
      std::string why, body;
      if (!have_file || !read_text(a.result_file, body)) why = "no result file " + a.result_file;
      else if (c.check_result) {
        try {
          c.check_result(a.result_file);
        } catch (const std::exception& e) {
          why = e.what();
        }
      }
      if (why.empty()) {
        if (body.empty() || body.back() != '\n') body += '\n';
        const std::string path = res.dir + "/results/" + run.id + ".yaml";
        write_file_atomically(path,
                              header_line(run.id, fnv1a64_hex(run.config_text)) + "\n" + body + kTrailer +
                                  fnv1a64_hex(body),
                              "campaign result");
        rep.accepted = true;
        rep.result_file = path;
        rep.reason.clear();
        emit(Event::Kind::Accepted, i, attempt, path);
        return false;
      }
      // exit 0 without a complete result: an interrupted write or a lost file, worth another try
      reason = "exit code 0 but the result is not complete: " + why;
      retry = true;
    }
    if (retry && attempt < o.max_attempts) {
      emit(Event::Kind::Retry, i, attempt, reason);
      return true;
    }
    rep.reason = reason + (attempt > 1 ? " (" + std::to_string(attempt) + " attempts)" : "");
    rep.result_file = have_file ? a.result_file : "";
    emit(Event::Kind::Failed, i, attempt, rep.reason);
    return false;
  };

  try {
    if (o.backend == "slurm") SlurmBackend(o).run(c, res.dir, todo, done, on_event);
    else LocalBackend(o).run(c, res.dir, todo, done, on_event);
  } catch (...) {
    // an event handler threw (e.g. a cancelled request): a temporary folder goes with it
    std::error_code ec;
    if (res.temporary && !std::getenv("REGOLITH_KEEP_BATCH_FILES")) fs::remove_all(res.dir, ec);
    throw;
  }
  res.stopped = o.stop && o.stop->load();
  for (std::size_t i : todo) {
    RunReport& rep = res.runs[i];
    if (!rep.accepted && rep.reason.empty()) rep.reason = res.stopped ? "stopped before it finished" : "not run";
  }
  return res;
}

}  // namespace regolith::campaign
