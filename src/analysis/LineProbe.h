#pragma once
// A probe along a line segment: the velocity or the pressure of the fluid particles
// within half a bin of the line, in bins along it, averaged over a time window (time-
// weighted) or taken at one instant. Used for profiles across a channel and pressure
// along it.
#include <string>
#include <vector>

#include "core/Domain.h"
#include "core/ParticleSet.h"
#include "core/StateStream.h"

namespace fibermps {

struct LineProbeSpec {
  std::string name;                 // the CSV is probe_<name>.csv
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  bool velocity = true;             // false: pressure
  double start = 0.0, end = 0.0;    // window; start == end samples one instant
  int bins = 0;
  double halfWidth = 0.0;           // how far from the line a particle may be
};

class LineProbe {
 public:
  explicit LineProbe(LineProbeSpec spec);
  const LineProbeSpec& spec() const { return spec_; }
  // Called after each step with the time at its end and its length.
  void sample(const ParticleSet& particles, const Domain& domain, double time, double dt);
  bool hasSamples() const { return weightSum_ > 0.0; }

  struct Bin {
    double s = 0.0;          // distance along the line of the bin centre
    Vec2 point = Vec2::Zero();
    long samples = 0;        // particle samples that fell in the bin
    Vec2 velocity = Vec2::Zero();
    double pressure = 0.0;
  };
  std::vector<Bin> result() const;  // bins without samples have samples == 0
  std::string csv() const;
  // The sums so far, for checkpoints.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  LineProbeSpec spec_;
  std::vector<double> weight_;
  std::vector<Vec2> velocitySum_;
  std::vector<double> pressureSum_;
  std::vector<long> count_;
  double weightSum_ = 0.0;
};

}  // namespace fibermps
