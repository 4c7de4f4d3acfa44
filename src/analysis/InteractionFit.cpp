#include "analysis/InteractionFit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

namespace fibermps {
namespace {

std::string format(const char* pattern, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, a);
  return buffer;
}

const char* kColours[] = {"#4472c4", "#ed7d31", "#70ad47", "#7030a0", "#c00000", "#00b0f0"};

}  // namespace

std::string InteractionFit::describe() const {
  switch (bound) {
    case Bound::Inside: return "C_I = " + format("%.3g", fitted);
    case Bound::BelowRange: return "C_I < " + format("%.3g", interaction.front());
    case Bound::AboveRange: return "C_I > " + format("%.3g", interaction.back());
    case Bound::NoFibers: break;
  }
  return "no fibers";
}

std::vector<InteractionFit> fitInteraction(const std::vector<RegionSample>& samples) {
  std::vector<std::string> order;
  std::map<std::string, const RegionSample*> latest;
  for (const RegionSample& s : samples) {
    if (s.model.empty()) continue;
    if (!latest.count(s.region)) order.push_back(s.region);
    latest[s.region] = &s;
  }
  std::vector<InteractionFit> fits;
  for (const std::string& name : order) {
    const RegionSample& s = *latest[name];
    InteractionFit fit;
    fit.region = name;
    fit.time = s.time;
    fit.fibers = s.stats.total;
    fit.fiberA11 = s.stats.a11;
    std::vector<std::size_t> byCi(s.model.size());
    std::iota(byCi.begin(), byCi.end(), 0);
    std::sort(byCi.begin(), byCi.end(), [&](std::size_t a, std::size_t b) { return s.model[a].interaction < s.model[b].interaction; });
    for (std::size_t c : byCi) {
      fit.interaction.push_back(s.model[c].interaction);
      fit.modelA11.push_back(s.model[c].a11);
    }
    if (fit.fibers > 0) {
      const std::vector<double>& x = fit.interaction;
      const std::vector<double>& y = fit.modelA11;
      const double target = fit.fiberA11;
      // The first crossing along C_I; outside the curve, the end whose side the fibers are on
      // (diffusion lowers a11: fibers above the whole curve ask for less C_I than its start).
      fit.bound = target > y.front() ? InteractionFit::Bound::BelowRange : InteractionFit::Bound::AboveRange;
      if (x.size() == 1 && target == y.front()) {
        fit.bound = InteractionFit::Bound::Inside;
        fit.fitted = x.front();
      }
      for (std::size_t k = 0; k + 1 < x.size(); ++k) {
        const double lo = std::min(y[k], y[k + 1]), hi = std::max(y[k], y[k + 1]);
        if (target < lo || target > hi) continue;
        const double t = y[k + 1] == y[k] ? 0.0 : (target - y[k]) / (y[k + 1] - y[k]);
        fit.fitted = x[k] + t * (x[k + 1] - x[k]);
        fit.bound = InteractionFit::Bound::Inside;
        break;
      }
      if (fit.bound != InteractionFit::Bound::Inside && y.back() > y.front() && x.size() > 1)
        fit.bound = target > y.back() ? InteractionFit::Bound::AboveRange : InteractionFit::Bound::BelowRange;
    }
    fits.push_back(fit);
  }
  return fits;
}

std::string interactionFitSvg(const std::vector<InteractionFit>& fits, const std::string& title) {
  constexpr double W = 480, H = 320, left = 70, top = 50, right = 250, bottom = 50;
  double smallest = 1.0, largest = 1e-3, lo = 1.0, hi = 0.5;
  for (const InteractionFit& f : fits) {
    for (double c : f.interaction)
      if (c > 0) smallest = std::min(smallest, c), largest = std::max(largest, c);
    for (double a : f.modelA11) lo = std::min(lo, a), hi = std::max(hi, a);
    if (f.fibers > 0) lo = std::min(lo, f.fiberA11), hi = std::max(hi, f.fiberA11);
  }
  lo = std::max(0.0, std::floor(lo * 20) / 20);
  hi = std::min(1.0, std::ceil(hi * 20) / 20);
  if (hi <= lo) hi = lo + 0.05;
  const double xMin = std::log10(smallest) - 1.0, xMax = std::log10(std::max(largest, smallest * 10));
  const auto px = [&](double c) { return left + W * ((c > 0 ? std::log10(c) : xMin) - xMin) / (xMax - xMin); };
  const auto py = [&](double a) { return top + H * (hi - a) / (hi - lo); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + W + right << "\" height=\"" << top + H + bottom
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" font-size=\"14\">" << title << "</text>\n"
      << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W << "\" height=\"" << H
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (int e = static_cast<int>(std::floor(xMin)) + 1; e <= static_cast<int>(std::floor(xMax)); ++e)  // 0 sits at xMin
    svg << "<text x=\"" << px(std::pow(10.0, e)) << "\" y=\"" << top + H + 14 << "\" text-anchor=\"middle\">"
        << format("%g", std::pow(10.0, e)) << "</text>\n";
  svg << "<text x=\"" << left << "\" y=\"" << top + H + 14 << "\" text-anchor=\"middle\">0</text>\n";
  for (double a = lo; a <= hi + 1e-9; a += 0.05)
    svg << "<text x=\"" << left - 6 << "\" y=\"" << py(a) + 4 << "\" text-anchor=\"end\">" << format("%.2f", a)
        << "</text>\n";
  svg << "<text x=\"" << left + W / 2 << "\" y=\"" << top + H + 44
      << "\" text-anchor=\"middle\">interaction coefficient C_I (log; 0 at the left edge)</text>\n"
      << "<text x=\"16\" y=\"" << top + H / 2 << "\" transform=\"rotate(-90 16 " << top + H / 2
      << ")\" text-anchor=\"middle\">a11</text>\n";
  for (std::size_t r = 0; r < fits.size(); ++r) {
    const InteractionFit& f = fits[r];
    const char* colour = kColours[r % 6];
    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
    for (std::size_t k = 0; k < f.interaction.size(); ++k)
      svg << format("%.1f", px(f.interaction[k])) << "," << format("%.1f", py(f.modelA11[k])) << " ";
    svg << "\"/>\n";
    for (std::size_t k = 0; k < f.interaction.size(); ++k)
      svg << "<circle cx=\"" << format("%.1f", px(f.interaction[k])) << "\" cy=\"" << format("%.1f", py(f.modelA11[k]))
          << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
    if (f.fibers > 0)
      svg << "<line x1=\"" << left << "\" x2=\"" << left + W << "\" y1=\"" << format("%.1f", py(f.fiberA11)) << "\" y2=\""
          << format("%.1f", py(f.fiberA11)) << "\" stroke=\"" << colour << "\" stroke-dasharray=\"6 4\"/>\n";
    svg << "<text x=\"" << left + W + 10 << "\" y=\"" << top + 14 + 42 * r << "\" fill=\"" << colour << "\">" << f.region
        << ": model (line)</text>\n<text x=\"" << left + W + 10 << "\" y=\"" << top + 28 + 42 * r << "\" fill=\""
        << colour << "\">fibers " << format("%.3f", f.fiberA11) << " (dashed), " << f.describe() << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace fibermps
