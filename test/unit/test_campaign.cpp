// The campaign runner on its local back end with a stand-in tool (a shell script that squares the
// number in its configuration): a worker killed with SIGKILL from the test is re-run and the
// campaign succeeds; a campaign stopped mid-way and resumed runs only the missing runs and gives
// the same bytes as an uninterrupted one; incomplete, garbled or foreign result files are
// rejected (at acceptance and on resume); a tool's own failure is not retried; a folder holding
// another campaign is refused. The expected answers (n^2) are computed here, not by the runner.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "campaign/campaign.hpp"

using namespace regolith;
using namespace regolith::campaign;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const std::string& p, const std::string& t) { std::ofstream(p, std::ios::binary) << t; }

struct Fixture : ::testing::Test {
  fs::path root;
  std::string tool;
  void SetUp() override {
    root = fs::path(::testing::TempDir()) / ("campaign_test_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
    tool = (root / "square_tool").string();
    // CONFIG --result-file FILE: two progress lines, then "value, square, end" written atomically.
    // FAKE_TRUNCATE_DIR: the first attempt of each run writes half a file and exits 0.
    // FAKE_FAIL_VALUE: that value exits 4 with a message, as a tool's own failure does.
    spit(tool,
         "#!/bin/sh\n"
         "v=$(sed -n 's/^value: //p' \"$1\")\n"
         "echo \"PROGRESS start $v\"\n"
         "sleep ${FAKE_SLEEP:-0.1}\n"
         "echo \"PROGRESS half $v\"\n"
         "sleep ${FAKE_SLEEP:-0.1}\n"
         "if [ \"${FAKE_FAIL_VALUE:-x}\" = \"$v\" ]; then echo \"no square for $v\" >&2; exit 4; fi\n"
         "if [ -n \"${FAKE_TRUNCATE_DIR:-}\" ] && [ ! -e \"$FAKE_TRUNCATE_DIR/$v\" ]; then\n"
         "  touch \"$FAKE_TRUNCATE_DIR/$v\"; printf 'value: %s\\nsquare: [' \"$v\" > \"$3\"; exit 0; fi\n"
         "printf 'value: %s\\nsquare: %s\\nend: true\\n' \"$v\" $((v * v)) > \"$3.part\" && mv \"$3.part\" \"$3\"\n");
    ::chmod(tool.c_str(), 0755);
    ::unsetenv("FAKE_TRUNCATE_DIR");
    ::unsetenv("FAKE_FAIL_VALUE");
    ::setenv("FAKE_SLEEP", "0.1", 1);
  }
  void TearDown() override {
    ::unsetenv("FAKE_TRUNCATE_DIR");
    ::unsetenv("FAKE_FAIL_VALUE");
    fs::remove_all(root);
  }
  Campaign squares(int n) const {
    Campaign c;
    c.name = "squares";
    c.tool = tool;
    for (int i = 0; i < n; ++i) c.runs.push_back({"run_" + std::to_string(i), "value: " + std::to_string(i + 2)});
    c.check_result = [](const std::string& p) {
      const YAML::Node m = YAML::LoadFile(p);
      if (!m["end"] || !m["end"].as<bool>() || !m["square"]) throw std::runtime_error(p + ": incomplete");
      (void)m["square"].as<long>();
    };
    return c;
  }
  static long square_in(const std::string& result_file) { return YAML::LoadFile(result_file)["square"].as<long>(); }
};

}  // namespace

TEST_F(Fixture, WorkerKilledWithSigkillIsRerun) {
  const Campaign c = squares(3);
  CampaignOptions o;
  o.max_processes = 2;
  std::map<std::size_t, long> pid;
  int killed = 0, retries = 0, started = 0;
  std::string retry_text;
  const CampaignResult r = run_campaign(c, o, [&](const Event& e) {
    if (e.kind == Event::Kind::Started) {
      pid[e.run] = long(e.id);
      ++started;
    }
    if (e.kind == Event::Kind::Line && e.run == 1 && e.attempt == 1 && e.text.rfind("PROGRESS start", 0) == 0) {
      ASSERT_EQ(::kill(pid_t(pid[1]), SIGKILL), 0);
      ++killed;
    }
    if (e.kind == Event::Kind::Retry) {
      ++retries;
      retry_text = e.text;
    }
  });
  EXPECT_EQ(killed, 1);
  EXPECT_EQ(retries, 1);
  EXPECT_EQ(started, 4);  // three runs, one of them twice
  EXPECT_NE(retry_text.find("signal 9"), std::string::npos) << retry_text;
  ASSERT_EQ(r.accepted(), 3u);
  EXPECT_EQ(r.runs[1].attempts, 2);
  EXPECT_EQ(r.runs[0].attempts, 1);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(square_in(r.runs[i].result_file), long(i + 2) * (i + 2)) << i;
  EXPECT_TRUE(r.temporary);
  fs::remove_all(r.dir);
}

TEST_F(Fixture, KilledEveryTimeFailsWithItsReasonAfterMaxAttempts) {
  const Campaign c = squares(2);
  CampaignOptions o;
  o.max_processes = 1;
  o.max_attempts = 2;
  o.dir = (root / "camp").string();
  std::map<std::size_t, long> pid;
  const CampaignResult r = run_campaign(c, o, [&](const Event& e) {
    if (e.kind == Event::Kind::Started) pid[e.run] = long(e.id);
    if (e.kind == Event::Kind::Line && e.run == 0) ::kill(pid_t(pid[0]), SIGKILL);
  });
  EXPECT_FALSE(r.runs[0].accepted);
  EXPECT_EQ(r.runs[0].attempts, 2);
  EXPECT_NE(r.runs[0].reason.find("signal 9"), std::string::npos) << r.runs[0].reason;
  EXPECT_NE(r.runs[0].reason.find("2 attempts"), std::string::npos) << r.runs[0].reason;
  EXPECT_TRUE(r.runs[1].accepted);
  EXPECT_EQ(r.missing(), std::vector<std::string>{"run_0"});
}

TEST_F(Fixture, ToolsOwnFailureIsNotRetried) {
  ::setenv("FAKE_FAIL_VALUE", "3", 1);
  const Campaign c = squares(2);
  int retries = 0;
  const CampaignResult r = run_campaign(c, {}, [&](const Event& e) { retries += e.kind == Event::Kind::Retry; });
  EXPECT_EQ(retries, 0);
  EXPECT_TRUE(r.runs[0].accepted);
  ASSERT_FALSE(r.runs[1].accepted);
  EXPECT_EQ(r.runs[1].attempts, 1);
  EXPECT_EQ(r.runs[1].reason, "exit code 4");
  EXPECT_NE(r.runs[1].outcome.stderr_tail.find("no square for 3"), std::string::npos);
  fs::remove_all(r.dir);
}

TEST_F(Fixture, StopMidwayThenResumeGivesTheSameBytes) {
  const Campaign c = squares(5);
  // uninterrupted
  CampaignOptions full;
  full.dir = (root / "full").string();
  full.max_processes = 2;
  const CampaignResult a = run_campaign(c, full);
  ASSERT_EQ(a.accepted(), 5u);
  // stopped after the second accepted result
  CampaignOptions o;
  o.dir = (root / "stopped").string();
  o.max_processes = 2;
  std::atomic<bool> stop{false};
  o.stop = &stop;
  int accepted = 0;
  const CampaignResult s = run_campaign(c, o, [&](const Event& e) {
    if (e.kind == Event::Kind::Accepted && ++accepted == 2) stop = true;
  });
  EXPECT_TRUE(s.stopped);
  ASSERT_GE(s.accepted(), 2u);
  ASSERT_LT(s.accepted(), 5u);
  EXPECT_FALSE(s.missing().empty());
  // the same folder without resume is refused; with resume only the missing runs run
  stop = false;
  EXPECT_THROW(run_campaign(c, o), std::runtime_error);
  o.resume = true;
  int resumed = 0, started = 0;
  const CampaignResult b = run_campaign(c, o, [&](const Event& e) {
    resumed += e.kind == Event::Kind::Resumed;
    started += e.kind == Event::Kind::Started;
  });
  EXPECT_EQ(std::size_t(resumed), s.accepted());
  EXPECT_EQ(std::size_t(started), 5 - s.accepted());
  ASSERT_EQ(b.accepted(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(slurp(b.runs[i].result_file), slurp(a.runs[i].result_file)) << i;
    EXPECT_EQ(square_in(b.runs[i].result_file), long(i + 2) * long(i + 2));
  }
  // resuming a finished campaign runs nothing
  started = 0;
  const CampaignResult again = run_campaign(c, o, [&](const Event& e) { started += e.kind == Event::Kind::Started; });
  EXPECT_EQ(started, 0);
  EXPECT_EQ(again.accepted(), 5u);
}

TEST_F(Fixture, IncompleteToolResultIsRejectedAndRerun) {
  const fs::path marks = root / "marks";
  fs::create_directories(marks);
  ::setenv("FAKE_TRUNCATE_DIR", marks.c_str(), 1);
  const Campaign c = squares(2);
  std::vector<std::string> retry;
  const CampaignResult r = run_campaign(c, {}, [&](const Event& e) {
    if (e.kind == Event::Kind::Retry) retry.push_back(e.text);
  });
  ASSERT_EQ(retry.size(), 2u);
  EXPECT_NE(retry[0].find("not complete"), std::string::npos) << retry[0];
  ASSERT_EQ(r.accepted(), 2u);
  EXPECT_EQ(square_in(r.runs[0].result_file), 4);
  EXPECT_EQ(square_in(r.runs[1].result_file), 9);
  fs::remove_all(r.dir);
}

TEST_F(Fixture, GarbledTruncatedOrForeignAcceptedResultsAreRejectedOnResume) {
  const Campaign c = squares(4);
  CampaignOptions o;
  o.dir = (root / "camp").string();
  o.max_processes = 2;
  const CampaignResult a = run_campaign(c, o);
  ASSERT_EQ(a.accepted(), 4u);
  std::vector<std::string> good;
  for (const auto& rep : a.runs) good.push_back(slurp(rep.result_file));
  // run_0: truncated (its end line lost); run_1: one digit changed (still valid YAML);
  // run_2: another run's file; run_3 untouched
  spit(a.runs[0].result_file, good[0].substr(0, good[0].size() - 20));
  std::string g = good[1];
  g[g.find("square: 9") + 8] = '8';
  spit(a.runs[1].result_file, g);
  spit(a.runs[2].result_file, good[3]);
  o.resume = true;
  std::map<std::size_t, std::string> rejected;
  int resumed = 0;
  const CampaignResult b = run_campaign(c, o, [&](const Event& e) {
    if (e.kind == Event::Kind::Rejected) rejected[e.run] = e.text;
    resumed += e.kind == Event::Kind::Resumed;
  });
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].find("incomplete"), std::string::npos) << rejected[0];
  EXPECT_NE(rejected[1].find("garbled"), std::string::npos) << rejected[1];
  EXPECT_NE(rejected[2].find("another run"), std::string::npos) << rejected[2];
  EXPECT_EQ(resumed, 1);
  ASSERT_EQ(b.accepted(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(slurp(b.runs[i].result_file), good[i]) << i;
  EXPECT_TRUE(fs::exists(a.runs[1].result_file + ".rejected"));
}

TEST_F(Fixture, FolderOfAnotherCampaignAndBadOptionsAreRefused) {
  CampaignOptions o;
  o.dir = (root / "camp").string();
  ASSERT_EQ(run_campaign(squares(2), o).accepted(), 2u);
  o.resume = true;
  try {
    run_campaign(squares(3), o);
    ADD_FAILURE() << "a folder of another campaign was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds another campaign"), std::string::npos) << e.what();
  }
  auto refused = [&](const CampaignOptions& x, const Campaign& c, const std::string& field) {
    try {
      run_campaign(c, x);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  CampaignOptions bad;
  bad.backend = "pbs";
  refused(bad, squares(1), "backend");
  bad = {};
  bad.max_attempts = 0;
  refused(bad, squares(1), "max_attempts");
  bad = {};
  bad.backend = "slurm";
  refused(bad, squares(1), "slurm.shared_dir");
  Campaign dup = squares(2);
  dup.runs[1].id = dup.runs[0].id;
  refused({}, dup, "campaign.runs[1].id");
  Campaign slash = squares(1);
  slash.runs[0].id = "../x";
  refused({}, slash, "campaign.runs[0].id");
}
