#pragma once
// Reads the interaction coefficient C_I off a run (paper Fig. 11): for each region, the
// continuum model's a11 at each C_I of the run against the explicit fibers' a11, and the
// C_I where the model's curve meets the fibers' value.
#include <string>
#include <vector>

#include "analysis/RegionOrientation.h"

namespace fibermps {

struct InteractionFit {
  std::string region;
  double time = 0.0;
  long fibers = 0;
  double fiberA11 = 0.0;
  std::vector<double> interaction, modelA11;  // sorted by C_I
  // Where the model's a11 (linear between the C_I values) equals the fibers': inside the
  // range, or its end the fibers lie beyond (below: even the smallest C_I gives less
  // alignment than the fibers, so C_I < interaction.front()).
  enum class Bound { Inside, BelowRange, AboveRange, NoFibers } bound = Bound::NoFibers;
  double fitted = 0.0;
  std::string describe() const;  // e.g. "C_I = 0.0031" or "C_I < 0.001"
};

// One fit per region, at its last sample. Samples without model columns give none.
std::vector<InteractionFit> fitInteraction(const std::vector<RegionSample>& samples);
// a11 against C_I for every region on one chart (C_I on a log axis, 0 one decade below
// the smallest positive value), each region's fiber value as a dashed line.
std::string interactionFitSvg(const std::vector<InteractionFit>& fits, const std::string& title);

}  // namespace fibermps
