#pragma once
/// @file
/// Database preparations (PrepareDatabase: per class and stable pose the features and lookup
/// tables registration needs) kept for reuse across episodes.

#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"

namespace vantage::planner {

/// A campaign prepares once in its parent process and every forked worker reads the copy it
/// inherited; without one, each episode prepares its own (about a fifth of an episode's CPU
/// time). An entry is keyed by the database's directory and classes and by the perception
/// parameters except `threads` (which does not change the result), so a mismatched entry is
/// never used.
class PreparationCache {
 public:
  /// Starts preparing the entry in the background and returns at once (nothing when it is
  /// there or under way already): a lone episode overlaps it with loading meshes and scanning.
  void Start(const ObjectDatabase& database, const PerceptionParams& params);
  /// The entry: prepared now when it was not, waited for when it is under way. Thread-safe.
  /// @throws what PrepareDatabase throws (a failed background preparation rethrows here).
  const PreparedDatabase& Get(const ObjectDatabase& database, const PerceptionParams& params);
  size_t size() const;

 private:
  using Entry = std::shared_future<std::shared_ptr<const PreparedDatabase>>;
  Entry Find(const ObjectDatabase& database, const PerceptionParams& params, std::launch launch);
  std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
  std::map<std::string, Entry> entries_;
};

}  // namespace vantage::planner
