#pragma once
// Wall time spent in each named stage of the step, in the order stages first ran.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "core/StateStream.h"

namespace fibermps {

class StageTimers {
 public:
  void add(const std::string& stage, double seconds);
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }
  bool has(const std::string& stage) const;
  // The times so far, for checkpoints: a resumed run reports the whole run's stages.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

// Adds the time between construction and destruction to one stage.
class ScopedStageTimer {
 public:
  ScopedStageTimer(StageTimers& timers, const char* stage)
      : timers_(timers), stage_(stage), start_(std::chrono::steady_clock::now()) {}
  ~ScopedStageTimer() {
    timers_.add(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  ScopedStageTimer(const ScopedStageTimer&) = delete;
  ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

 private:
  StageTimers& timers_;
  const char* stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fibermps
