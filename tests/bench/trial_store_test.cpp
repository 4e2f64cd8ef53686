// The trial store: what is recorded comes back whole, out-of-order and non-finite input is
// refused, and a writer killed with SIGKILL at random moments leaves every trial it committed
// intact and none half-written, so a resumed run continues at the next trial.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "swimbench/bench/trial/trial_store.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("sb-store-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p / "trials.sqlite";
}

// Trial i's content is a function of i, so a survivor can be checked field by field.
StoredTrial trial(int i) {
  StoredTrial t;
  t.index = i;
  t.kind = i % 3 == 0 ? TrialKind::kIdentify : TrialKind::kRefine;
  for (int k = 0; k < 20; ++k) t.parameters.push_back(i + 0.1 * k);
  t.started_s = 1.8e9 + i;
  t.finished_s = 1.8e9 + i + 0.5;
  t.valid = i % 4 != 1;
  t.reason = t.valid ? "" : "tracking lost: 10 of 300 frames valid";
  t.displacement = t.valid ? 0.1 + 0.001 * i : std::nan("");
  t.cost = 0.7;
  t.efficiency = t.valid ? t.displacement / t.cost : std::nan("");
  t.truth_displacement = 0.1 + 0.001 * i;
  return t;
}

void expect_same(const StoredTrial& a, const StoredTrial& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.started_s, b.started_s);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(std::isnan(a.displacement), std::isnan(b.displacement));
  if (!std::isnan(a.displacement)) {
    EXPECT_EQ(a.displacement, b.displacement);
  }
  EXPECT_EQ(a.truth_displacement, b.truth_displacement);
}

TEST(TrialStore, WhatIsRecordedComesBackWhole) {
  const fs::path path = scratch("roundtrip");
  {
    TrialStore s(path.string());
    s.set_meta("version", "0.1.0");
    for (int i = 0; i < 3; ++i) s.record(trial(i));
    StoredTrial skip = trial(5);
    EXPECT_THROW(s.record(skip), TrialStoreError);  // trial 3 is next
    StoredTrial again = trial(1);
    EXPECT_THROW(s.record(again), TrialStoreError);  // never overwritten
    StoredTrial bad = trial(3);
    bad.parameters[4] = std::nan("");
    EXPECT_THROW(s.record(bad), TrialStoreError);
  }
  TrialStore s(path.string());
  EXPECT_EQ(s.meta("version").value_or(""), "0.1.0");
  EXPECT_FALSE(s.meta("missing").has_value());
  const auto back = s.trials();
  ASSERT_EQ(back.size(), 3U);
  for (int i = 0; i < 3; ++i) expect_same(back[i], trial(i));
  EXPECT_TRUE(std::isnan(back[1].efficiency));  // an invalid trial has no number, not a zero
  EXPECT_EQ(s.next_index(), 3);
}

TEST(TrialStore, SurvivesBeingKilledAtRandomMoments) {
  const fs::path path = scratch("kill");
  std::mt19937 rng(7);
  int committed_before = 0;
  for (int round = 0; round < 10; ++round) {
    const pid_t child = ::fork();
    if (child == 0) {
      // The writer: resumes where the store is and records trials as fast as it can.
      TrialStore s(path.string());
      for (int i = s.next_index();; ++i) s.record(trial(i));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20 + rng() % 120));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer ended by itself in round " << round;
    TrialStore s(path.string());
    const auto back = s.trials();
    ASSERT_EQ(static_cast<int>(back.size()), s.next_index());
    EXPECT_GE(static_cast<int>(back.size()), committed_before) << "committed trials were lost";
    for (std::size_t i = 0; i < back.size(); ++i) expect_same(back[i], trial(static_cast<int>(i)));
    committed_before = static_cast<int>(back.size());
  }
  EXPECT_GT(committed_before, 10);
}

TEST(TrialStore, RefusesAFileThatIsNotAStore) {
  const fs::path path = scratch("junk");
  std::ofstream(path) << "this is not an SQLite database, just some text that is long enough\n";
  try {
    TrialStore s(path.string());
    s.trials();
    ADD_FAILURE() << "opened a text file as a trial store";
  } catch (const TrialStoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swimbench::bench
