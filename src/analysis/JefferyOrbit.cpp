#include "analysis/JefferyOrbit.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fibermps {

double jefferyAngle(double r, double shearRate, double phi0, double t) {
  if (std::isinf(r)) {
    // A line: cot phi = cot phi0 + gamma_dot t, approaching the multiple of pi below phi0.
    const double floor = M_PI * std::floor(phi0 / M_PI), base = phi0 - floor;
    return base == 0.0 ? phi0 : floor + std::atan2(1.0, 1.0 / std::tan(base) + shearRate * t);
  }
  // tan phi = tan(theta) / r with theta = -gamma_dot r t / (r^2 + 1) + atan(r tan phi0);
  // phi and theta pass through the same multiples of pi/2, which fixes the branch.
  const double theta = -shearRate * r * t / (r * r + 1.0) + std::atan2(r * std::sin(phi0), std::cos(phi0));
  const double turns = std::round(theta / M_PI);
  const double base = std::atan(std::tan(theta - turns * M_PI) / r);
  return base + turns * M_PI;
}

double effectiveAspectRatio(double shearRate, double period) {
  const double g = shearRate * period / (2.0 * M_PI);
  return g >= 2.0 ? 0.5 * (g + std::sqrt(g * g - 4.0)) : 0.0;
}

JefferyTracker::JefferyTracker(double shearRate, const FiberSet& fibers)
    : shearRate_(shearRate), aspectRatio_(fibers.equivalentAspectRatio), fiberCount_(fibers.size()) {
  sample(0.0, fibers);
}

void JefferyTracker::sample(double time, const FiberSet& fibers) {
  times_.push_back(time);
  std::vector<double> row;
  row.reserve(fibers.size());
  for (const Fiber& f : fibers.fibers) row.push_back(f.angle);
  angles_.push_back(std::move(row));
}

double JefferyTracker::period(std::size_t f) const {
  if (times_.size() < 2) return 0.0;
  const double phi0 = angles_[0][f];
  std::vector<double> passes = {times_[0]};
  int next = 1;  // looking for phi0 - next pi (the fiber turns clockwise in this shear)
  for (std::size_t s = 1; s < times_.size(); ++s) {
    const double target = phi0 - next * M_PI;
    const double a = angles_[s - 1][f], b = angles_[s][f];
    if (a > target && b <= target) {
      passes.push_back(times_[s - 1] + (times_[s] - times_[s - 1]) * (a - target) / (a - b));
      ++next;
    }
  }
  if (passes.size() < 2) return 0.0;
  return 2.0 * (passes.back() - passes.front()) / static_cast<double>(passes.size() - 1);
}

std::string JefferyTracker::csv() const {
  std::ostringstream out;
  out.precision(10);
  out << "time";
  for (std::size_t f = 0; f < fiberCount_; ++f) out << ",angle_deg_" << f;
  out << "\n";
  for (std::size_t s = 0; s < times_.size(); ++s) {
    out << times_[s];
    for (double a : angles_[s]) out << "," << a * 180.0 / M_PI;
    out << "\n";
  }
  return out.str();
}

std::string JefferyTracker::svg() const {
  const double width = 720, left = 70, right = 20, bottom = 50;
  const double top = 40 + 16.0 * static_cast<double>(std::min<std::size_t>(fiberCount_, 8));
  const double height = top + 330 + bottom;
  const double tEnd = std::max(times_.back(), 1e-12);
  double lo = 90.0, hi = 90.0;
  for (const auto& row : angles_)
    for (double a : row) {
      lo = std::min(lo, a * 180.0 / M_PI);
      hi = std::max(hi, a * 180.0 / M_PI);
    }
  lo = 45.0 * std::floor(lo / 45.0);
  hi = 45.0 * std::ceil(hi / 45.0);
  if (hi - lo < 45.0) hi = lo + 45.0;
  const auto X = [&](double t) { return left + (width - left - right) * t / tEnd; };
  const auto Y = [&](double deg) { return top + (height - top - bottom) * (hi - deg) / (hi - lo); };
  std::ostringstream out;
  out.precision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (double deg = lo; deg <= hi + 1e-9; deg += 45.0) {
    out << "<line x1=\"" << left << "\" y1=\"" << Y(deg) << "\" x2=\"" << width - right << "\" y2=\"" << Y(deg)
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 8 << "\" y=\"" << Y(deg) + 4
        << "\" text-anchor=\"end\">" << deg << "</text>\n";
  }
  for (int k = 0; k <= 5; ++k) {
    const double t = tEnd * k / 5.0;
    out << "<text x=\"" << X(t) << "\" y=\"" << height - bottom + 18 << "\" text-anchor=\"middle\">" << t
        << "</text>\n";
  }
  out << "<text x=\"" << 0.5 * (left + width - right) << "\" y=\"" << height - 12
      << "\" text-anchor=\"middle\">time (s)</text>\n<text x=\"16\" y=\"" << 0.5 * (top + height - bottom)
      << "\" transform=\"rotate(-90 16 " << 0.5 * (top + height - bottom)
      << ")\" text-anchor=\"middle\">angle from x (degrees)</text>\n";
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << width - left - right << "\" height=\""
      << height - top - bottom << "\" fill=\"none\" stroke=\"black\"/>\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  std::ostringstream legend;
  std::ostringstream nominal;
  if (std::isinf(aspectRatio_))
    nominal << "infinity";
  else
    nominal << aspectRatio_;
  for (std::size_t f = 0; f < fiberCount_; ++f) {
    const char* colour = colours[f % 4];
    const auto curve = [&](const char* dash, auto angleAt) {
      out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\"" << dash << " points=\"";
      const std::size_t stride = std::max<std::size_t>(1, times_.size() / 600);
      for (std::size_t s = 0; s < times_.size(); s += stride)
        out << X(times_[s]) << "," << Y(angleAt(s) * 180.0 / M_PI) << " ";
      out << "\"/>\n";
    };
    curve("", [&](std::size_t s) { return angles_[s][f]; });
    const double phi0 = angles_[0][f];
    curve(" stroke-dasharray=\"6 4\"",
          [&](std::size_t s) { return jefferyAngle(aspectRatio_, shearRate_, phi0, times_[s]); });
    const double re = effectiveAspectRatio(shearRate_, period(f));
    if (re > 0)
      curve(" stroke-dasharray=\"2 3\"", [&](std::size_t s) { return jefferyAngle(re, shearRate_, phi0, times_[s]); });
    if (f >= 8) continue;  // the curves are all drawn; the legend names the first eight
    legend << "<text x=\"" << left << "\" y=\"" << 40 + 16 * f << "\" fill=\"" << colour << "\">fiber " << f
           << ": simulated (solid), Eq. 16 with the scene's r_e = " << nominal.str() << " (dashed)";
    if (re > 0) legend << ", Eq. 16 with the fitted r_e = " << re << " (dotted)";
    else legend << "; not yet half a turn, no r_e";
    legend << "</text>\n";
  }
  out << "<text x=\"" << left << "\" y=\"20\" font-weight=\"bold\">Jeffery orbit in shear at " << shearRate_
      << " 1/s: angle from x against time</text>\n"
      << legend.str() << "</svg>\n";
  return out.str();
}


void JefferyTracker::saveState(StateWriter& out) const {
  out.tag("jeffery");
  out.putList(times_);
  for (const std::vector<double>& sample : angles_) out.putList(sample);
}

void JefferyTracker::loadState(StateReader& in) {
  in.expectTag("jeffery");
  in.getList(times_);
  angles_.resize(times_.size());
  for (std::vector<double>& sample : angles_) in.getList(sample);
}

}  // namespace fibermps
