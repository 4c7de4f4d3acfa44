#include "analysis/OrientationPlot.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace fibermps {
namespace {
constexpr double kChartW = 220, kChartH = 140, kMargin = 30;
constexpr int kColumns = 3;

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}
}  // namespace

std::string orientationHistogramsSvg(const std::vector<RegionSample>& samples, const std::string& title) {
  // The latest sample of each region, in the order the regions first appear.
  std::vector<std::string> order;
  std::map<std::string, const RegionSample*> latest;
  for (const RegionSample& s : samples) {
    if (!latest.count(s.region)) order.push_back(s.region);
    latest[s.region] = &s;
  }
  double top = 0.0;  // one vertical scale for every chart, so they compare at a glance
  for (const auto& [name, s] : latest)
    for (std::size_t b = 0; b < s->stats.counts.size(); ++b) top = std::max(top, s->stats.fraction(b));
  top = top > 0 ? std::min(1.0, 1.1 * top) : 1.0;
  const int rows = (static_cast<int>(order.size()) + kColumns - 1) / kColumns;
  const double cellW = kChartW + 2 * kMargin, cellH = kChartH + 2.5 * kMargin;
  const double width = kColumns * cellW, height = rows * cellH + 40;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" font-size=\"14\">" << title << "</text>\n";
  for (std::size_t k = 0; k < order.size(); ++k) {
    const RegionSample& s = *latest[order[k]];
    const double x0 = (k % kColumns) * cellW + kMargin, y0 = 40 + (k / kColumns) * cellH + kMargin;
    svg << "<text x=\"" << x0 << "\" y=\"" << y0 - 8 << "\" font-weight=\"bold\">" << s.region << "</text>"
        << "<text x=\"" << x0 + 40 << "\" y=\"" << y0 - 8 << "\">"
        << (s.stats.total > 0 ? format("t = %.4g s, %g fibers, a11 = %.3f", s.time, static_cast<double>(s.stats.total),
                                       s.stats.a11)
                              : format("t = %.4g s, no fibers", s.time))
        << "</text>\n";
    svg << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kChartW << "\" height=\"" << kChartH
        << "\" fill=\"none\" stroke=\"#888\"/>\n";
    const std::size_t bins = s.stats.counts.size();
    for (std::size_t b = 0; b < bins; ++b) {
      const double h = kChartH * s.stats.fraction(b) / top, w = kChartW / bins;
      svg << "<rect x=\"" << format("%.2f", x0 + b * w + 1) << "\" y=\"" << format("%.2f", y0 + kChartH - h)
          << "\" width=\"" << format("%.2f", w - 2) << "\" height=\"" << format("%.2f", h) << "\" fill=\"#4472c4\"/>\n";
    }
    for (double deg : {0.0, 90.0, 180.0})
      svg << "<text x=\"" << x0 + kChartW * deg / 180.0 << "\" y=\"" << y0 + kChartH + 14
          << "\" text-anchor=\"middle\">" << deg << "</text>\n";
    svg << "<text x=\"" << x0 - 4 << "\" y=\"" << y0 + 4 << "\" text-anchor=\"end\">" << format("%.2f", top)
        << "</text><text x=\"" << x0 - 4 << "\" y=\"" << y0 + kChartH << "\" text-anchor=\"end\">0</text>\n";
  }
  svg << "<text x=\"10\" y=\"" << height - 8 << "\">angle from x (degrees), fraction of the region's fibers per "
      << (samples.empty() ? 10.0 : samples.front().stats.binDegrees) << " degree bin</text>\n</svg>\n";
  return svg.str();
}

}  // namespace fibermps
