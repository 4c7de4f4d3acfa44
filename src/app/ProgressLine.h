#pragma once
// Run progress on stderr: one line rewritten in place on a terminal, otherwise a plain
// line every few seconds at most, nothing with --quiet.
#include <chrono>
#include <cstddef>

namespace fibermps {

class ProgressLine {
 public:
  // step, time: where the run starts (a resumed run: where its checkpoint left it), so
  // that the rate and the ETA count only the steps made here.
  ProgressLine(bool quiet, long step, double time);
  void update(long step, double time, double endTime, double dt, std::size_t particles);
  void finish();

 private:
  bool quiet_;
  bool terminal_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  long lastStep_ = 0;
  double startTime_ = 0.0;
};

}  // namespace fibermps
