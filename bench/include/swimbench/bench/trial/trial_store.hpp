#pragma once
// The experiment's trial store: one SQLite file with every trial (its parameters, times,
// measurements, validity and reason) and the experiment's metadata. Each trial is one
// transaction with full sync, so a crash or a kill at any moment leaves every trial recorded
// before it whole and the one in flight absent: a resumed run continues at next_index().
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "swimbench/bench/trial/trial_kind.hpp"

struct sqlite3;

namespace swimbench::bench {

class TrialStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StoredTrial {
  int index = 0;
  TrialKind kind = TrialKind::kUnknown;      // stored as its text (describe)
  std::vector<double> parameters;            // what was run, as the refiner sees it
  double started_s = 0.0, finished_s = 0.0;  // seconds since the epoch
  bool valid = false;
  std::string reason;  // why not valid
  double displacement = 0.0, cost = 0.0, efficiency = 0.0;
  double truth_displacement = 0.0;    // simulation only; NaN in the tank
  double predicted_efficiency = 0.0;  // what the host's model said this trial would do
  // JSON: what the report and a resumed run need beyond the numbers (the commanded gait file,
  // the measured curvature field, the tracked trajectory, what planning identified).
  std::string details = "{}";
};

class TrialStore {
 public:
  explicit TrialStore(const std::string& path);  // creates or opens; TrialStoreError if not
  // A finished experiment's store for reading only: it works on a read-only copy (an archive, a
  // read-only mount) and never changes the file.
  static TrialStore read_only(const std::string& path);
  // Whether `path` holds a store: an empty file is none. Opening a path that does not exist yet
  // (an operator's `sqlite3` probe while a run starts) leaves an empty file; it is no experiment.
  // Throws std::filesystem::filesystem_error where the path cannot be looked at.
  static bool exists(const std::string& path);
  ~TrialStore();
  TrialStore(const TrialStore&) = delete;
  TrialStore& operator=(const TrialStore&) = delete;

  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;
  // Records trial `t`; its index must be next_index() (a trial is never overwritten or skipped).
  void record(const StoredTrial& t);
  std::vector<StoredTrial> trials() const;
  int next_index() const;

 private:
  struct ReadOnly {};
  TrialStore(const std::string& path, ReadOnly);
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace swimbench::bench
