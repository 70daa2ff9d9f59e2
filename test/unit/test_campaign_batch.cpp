// The triaxial batch (run_tool_batch on the campaign runner, the regolith_triaxial tool beside
// this test) losing nothing: a worker killed with SIGKILL mid-run is re-run and the batch's
// answer is the same bits as an undisturbed batch's; a batch stopped after its first accepted run
// throws campaign::Stopped naming the folder, and resumed gives the same bits with only the
// missing runs run. Three tiny tests (test/slurm/tiny_triaxial.yaml at three confining stresses,
// about a CPU second each). The reference is the undisturbed batch, compared field by field
// through the result file text without its wall-clock lines.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "campaign/campaign.hpp"
#include "protocols/tool_batch.hpp"
#include "protocols/triaxial.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

std::vector<TriaxialConfig> configs() {
  const TriaxialConfig base = TriaxialConfig::load("test/slurm/tiny_triaxial.yaml");
  return triaxial_configs_for_stresses(base, {5000, 10000, 20000});
}

// The result as its file's text, without the lines that hold wall-clock times.
std::string bits(const TriaxialResult& r) {
  const fs::path p = fs::path(::testing::TempDir()) / ("campaign_bits_" + std::to_string(::getpid()) + ".yaml");
  write_triaxial_result_yaml(r, p.string());
  std::ifstream f(p);
  std::string line, out;
  while (std::getline(f, line))
    if (line.find("wall_time") == std::string::npos) out += line + "\n";
  fs::remove(p);
  return out;
}

std::vector<TriaxialResult> batch(const std::vector<TriaxialConfig>& cfgs, const campaign::CampaignOptions& o,
                                  const campaign::EventFn& on_event,
                                  const TriaxialBatchProgressFn& progress = {}) {
  ToolBatchSpec spec;
  spec.tool_name = "regolith_triaxial";
  spec.tool = find_triaxial_tool(&spec.searched);
  spec.extra_args = {"--single"};
  spec.max_processes = 2;
  spec.campaign = o;
  spec.on_event = on_event;
  return run_tool_batch<TriaxialResult, TriaxialConfig, TriaxialProgress>(cfgs, spec, parse_triaxial_progress_line,
                                                                          progress, read_triaxial_result_yaml);
}

std::string campaign_bits(const TriaxialResult& r) { return bits(r); }

struct Reference {
  std::vector<std::string> bits;
  Reference() {
    for (const auto& r : run_triaxial_batch(configs(), 2)) {
      EXPECT_TRUE(r.ok) << r.error;
      EXPECT_GT(r.peak_deviatoric_stress, 0);
      bits.push_back(campaign_bits(r));
    }
  }
};

const Reference& reference() {
  static const Reference ref;
  return ref;
}
}  // namespace

TEST(CampaignBatch, KilledWorkerIsRerunWithTheSameBits) {
  ASSERT_FALSE(find_triaxial_tool().empty()) << "regolith_triaxial is not built next to this test";
  const auto& ref = reference();
  ASSERT_EQ(ref.bits.size(), 3u);
  std::map<std::size_t, long> pid;
  int killed = 0, retries = 0;
  const auto res = batch(
      configs(), {},
      [&](const campaign::Event& e) {
        if (e.kind == campaign::Event::Kind::Started) pid[e.run] = long(e.id);
        if (e.kind == campaign::Event::Kind::Retry) ++retries;
      },
      [&](std::size_t i, const TriaxialProgress&) {
        // the first progress line of run 1 comes from its first attempt: the simulation is under way
        if (i == 1 && killed == 0) {
          ASSERT_EQ(::kill(pid_t(pid[1]), SIGKILL), 0);
          ++killed;
        }
      });
  EXPECT_EQ(killed, 1);
  EXPECT_EQ(retries, 1);
  ASSERT_EQ(res.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(res[i].ok) << i << ": " << res[i].error;
    EXPECT_EQ(bits(res[i]), ref.bits[i]) << "run " << i;
  }
}

TEST(CampaignBatch, StoppedThenResumedGivesTheSameBits) {
  const auto& ref = reference();
  ASSERT_EQ(ref.bits.size(), 3u);
  const fs::path dir = fs::path(::testing::TempDir()) / ("campaign_batch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  campaign::CampaignOptions o;
  o.dir = dir.string();
  std::atomic<bool> stop{false};
  o.stop = &stop;
  std::string message;
  try {
    batch(configs(), o, [&](const campaign::Event& e) {
      if (e.kind == campaign::Event::Kind::Accepted) stop = true;
    });
    ADD_FAILURE() << "a stopped batch returned";
  } catch (const campaign::Stopped& e) {
    message = e.what();
  }
  EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
  EXPECT_NE(message.find("resume"), std::string::npos) << message;
  stop = false;
  o.resume = true;
  int resumed = 0, started = 0;
  const auto res = batch(configs(), o, [&](const campaign::Event& e) {
    resumed += e.kind == campaign::Event::Kind::Resumed;
    started += e.kind == campaign::Event::Kind::Started;
  });
  EXPECT_GE(resumed, 1);
  EXPECT_EQ(resumed + started, 3);
  ASSERT_EQ(res.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(res[i].ok) << i << ": " << res[i].error;
    EXPECT_EQ(bits(res[i]), ref.bits[i]) << "run " << i;
  }
  fs::remove_all(dir);
}
