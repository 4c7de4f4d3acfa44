#pragma once
// Fiber frames: DIR/fibers.pvd and DIR/fibers/fibers_NNNNNN.vtp, one line cell per fiber
// from end to end (its full length, N l0), with cell data fiber_id, angle (degrees from x
// in [0, 180)), direction (unit vector), a11 and a12 (the fiber's own p p^T),
// angular_velocity (rad/s, counter-clockwise positive) and contacts, and the field data
// of every frame (TimeValue, units; docs/output.md), and any extra cell fields (one value
// per fiber). A frame without fibers has the same arrays with no tuples.
#include <string>
#include <vector>

#include "core/FiberSet.h"
#include "core/NamedField.h"
#include "io/VtpSeries.h"

namespace fibermps {

class FiberFrameWriter {
 public:
  explicit FiberFrameWriter(std::string outputDir);
  // Throws std::runtime_error when a file cannot be written.
  void write(const FiberSet& fibers, double time, const std::vector<NamedField>& extra = {});
  long framesWritten() const { return series_.size(); }
  void saveState(StateWriter& out) const { series_.saveState(out); }
  void loadState(StateReader& in) { series_.loadState(in); }

 private:
  VtpSeries series_;
};

void writeFibersVtp(const FiberSet& fibers, const std::string& path, double time = 0.0,
                    const std::vector<NamedField>& extra = {});

}  // namespace fibermps
