#include "core/StageTimers.h"

namespace fibermps {

void StageTimers::add(const std::string& stage, double seconds) {
  for (auto& entry : entries_) {
    if (entry.first == stage) {
      entry.second += seconds;
      return;
    }
  }
  entries_.emplace_back(stage, seconds);
}

bool StageTimers::has(const std::string& stage) const {
  for (const auto& entry : entries_)
    if (entry.first == stage) return true;
  return false;
}


void StageTimers::saveState(StateWriter& out) const {
  out.tag("stage timers");
  out.put<std::uint64_t>(entries_.size());
  for (const auto& [stage, seconds] : entries_) {
    out.putText(stage);
    out.put(seconds);
  }
}

void StageTimers::loadState(StateReader& in) {
  in.expectTag("stage timers");
  entries_.resize(in.get<std::uint64_t>());
  for (auto& [stage, seconds] : entries_) {
    in.getText(stage);
    in.get(seconds);
  }
}

}  // namespace fibermps
