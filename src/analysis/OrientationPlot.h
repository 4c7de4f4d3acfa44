#pragma once
// The orientation histograms of all regions as small bar charts on one SVG page (paper
// Fig. 12-13): one chart per region, its latest sample, the fraction of fibers in each
// angle bin from 0 to 180 degrees, with the count and a11 in the title. Opens in a browser.
#include <string>
#include <vector>

#include "analysis/RegionOrientation.h"

namespace fibermps {

std::string orientationHistogramsSvg(const std::vector<RegionSample>& samples, const std::string& title);

}  // namespace fibermps
