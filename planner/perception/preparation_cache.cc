#include "planner/perception/preparation_cache.h"

namespace vantage::planner {

PreparationCache::Entry PreparationCache::Find(const ObjectDatabase& database,
                                               const PerceptionParams& params, std::launch launch) {
  PerceptionParams keyed = params;
  keyed.threads = 1;
  std::string key = database.dir().string() + "\n" + ToYaml(keyed);
  for (const ObjectClass& c : database.classes()) {
    key += "\n" + c.name + " " + std::to_string(c.cloud.p_O.size());
  }
  const std::lock_guard<std::mutex> lock(*mutex_);
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    // Deferred: the caller of Get prepares it on its own thread (no second thread to wait on).
    Entry entry =
        std::async(launch, [&database, params] {
          return std::make_shared<const PreparedDatabase>(PrepareDatabase(database, params));
        }).share();
    it = entries_.emplace(key, std::move(entry)).first;
  }
  return it->second;
}

void PreparationCache::Start(const ObjectDatabase& database, const PerceptionParams& params) {
  Find(database, params, std::launch::async);
}

const PreparedDatabase& PreparationCache::Get(const ObjectDatabase& database,
                                              const PerceptionParams& params) {
  return *Find(database, params, std::launch::deferred).get();
}

size_t PreparationCache::size() const {
  const std::lock_guard<std::mutex> lock(*mutex_);
  return entries_.size();
}

}  // namespace vantage::planner
