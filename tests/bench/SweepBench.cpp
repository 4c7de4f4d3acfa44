// Run time against error (not a test: writes figures). Runs four reference cases across
// families of settings and writes DIR/sweep.csv (case, family, setting, steps, wall
// seconds, error) and DIR/sweep.svg (error against wall time, log-log, one colour per
// family, the Pareto front of each case drawn through the points no faster run beats, the
// scene's default ringed):
//   poiseuille  scenes/straight_path.json to 0.08 s: profile L2 at x = 20 mm, % of 1.5 U;
//               spacing, Courant, solver (CHOLMOD or CG and its tolerance), Stokes iterations
//   couette     scenes/couette.json from rest at 0.09 Pa s to 0.02 s: L2 against the series
//               solution, % of the plate speed; implicit and explicit viscosity, dt_max
//   jeffery4    scenes/jeffery_ar4.json and jeffery_ar10.json: RMS angle against Eq. 16
//   jeffery10   over the first quarter period, degrees; Courant, solvers
// Usage: bench_sweep [--out DIR] [--long]   (DIR default: sweep; --long adds l0 = 0.125 mm
// for Poiseuille, about 35 minutes). About 12 minutes on 2 cores without --long.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/HeapPolicy.h"
#include "support/ChannelMetrics.h"
#include "support/CouetteMetrics.h"
#include "support/JefferyMetrics.h"
#include "support/RunScene.h"

namespace {

using namespace fibermps;
using Overrides = std::vector<std::string>;

struct Setting {
  std::string family, label;
  Overrides overrides;
  bool isDefault = false;
};

struct Case {
  std::string name, scene, errorName;
  Overrides base;
  std::function<double(const std::filesystem::path&)> error;
  std::vector<Setting> settings;
};

struct Point {
  std::string caseName, family, label;
  bool isDefault = false;
  long steps = 0;
  double seconds = 0.0, error = NAN;
  std::string status;
};

Overrides plus(Overrides a, const Overrides& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Case> cases(bool longRuns) {
  std::vector<Case> all;

  Case poiseuille{"poiseuille", "straight_path.json", "profile L2, % of 1.5 U", {}, nullptr, {}};
  poiseuille.error = [](const std::filesystem::path& dir) {
    return 100 * testing::channelFigures(dir, "probe_profile_x20.csv", "probe_pressure_centre.csv", 0.5, 5e-3, 200.0)
                     .profileL2;
  };
  poiseuille.settings = {
      {"default", "l0 0.25 mm, Courant 0.2, CHOLMOD, 4 Stokes iterations", {}, true},
      {"spacing", "l0 0.5 mm", testing::straightPathAtSpacing(0.5e-3)},
      {"courant", "Courant 0.1", {"time.courant=0.1"}},
      {"courant", "Courant 0.3", {"time.courant=0.3"}},
      {"solver", "CG 1e-8", {"pressure.solver=cg", "fluid.viscosity_solver=cg"}},
      {"solver", "CG 1e-6", {"pressure.solver=cg", "fluid.viscosity_solver=cg", "pressure.tolerance=1e-6"}},
      {"solver", "CG 1e-4", {"pressure.solver=cg", "fluid.viscosity_solver=cg", "pressure.tolerance=1e-4"}},
      {"stokes iterations", "1 Stokes iteration", {"fluid.stokes_iterations=1"}},
      {"stokes iterations", "2 Stokes iterations", {"fluid.stokes_iterations=2"}},
      {"stokes iterations", "8 Stokes iterations", {"fluid.stokes_iterations=8"}},
  };
  if (longRuns)
    poiseuille.settings.push_back(
        {"spacing", "l0 0.125 mm", plus(testing::straightPathAtSpacing(0.125e-3), {"fluid.stokes_relaxation=0.5"})});
  all.push_back(poiseuille);

  // The probe averages over the last 0.5 ms before 0.02 s (the profile is compared at 0.02 s).
  Case couette{"couette", "couette.json", "L2, % of V",
               {"fluid.viscosity=0.09", "time.end=0.02", "analysis.probes.0.window=[0.0195,0.02]"}, nullptr, {}};
  couette.error = [](const std::filesystem::path& dir) {
    const double nu = 0.09 / 900;
    return 100 * testing::couetteProfileError(dir / "probe_profile.csv", [&](double y) {
                   return testing::couetteStartupExact(y, 0.01975, nu);
                 }).rms;
  };
  couette.settings.push_back({"default", "auto viscosity, dt_max 1e-4", {}, true});
  for (const char* dt : {"4e-4", "2e-4", "1e-4", "5e-5"})
    couette.settings.push_back({"implicit", std::string("implicit, dt_max ") + dt,
                                {"fluid.viscosity_scheme=implicit", std::string("time.dt_max=") + dt}});
  for (const char* dt : {"1e-4", "2.5e-5"})
    couette.settings.push_back({"explicit", std::string("explicit, dt_max ") + dt,
                                {"fluid.viscosity_scheme=explicit", std::string("time.dt_max=") + dt}});
  all.push_back(couette);

  // The Jeffery orbits of aspect 4 and 10 (the ones ctest checks).
  for (int n : {4, 10}) {
    const std::string aspect = std::to_string(n);
    Case jeffery{"jeffery" + aspect, "jeffery_ar" + aspect + ".json", "RMS angle, degrees", {}, nullptr, {}};
    jeffery.error = [n](const std::filesystem::path& dir) { return testing::quarterRms(testing::readOrbit(dir / "jeffery.csv"), n); };
    jeffery.settings = {
        {"default", "Courant 0.2, CG", {}, true},
        {"courant", "Courant 0.1", {"time.courant=0.1"}},
        {"courant", "Courant 0.3", {"time.courant=0.3"}},
        {"courant", "Courant 0.6", {"time.courant=0.6"}},
        {"solver", "CHOLMOD", {"fluid.viscosity_solver=cholmod", "pressure.solver=cholmod"}},
    };
    all.push_back(jeffery);
  }
  return all;
}

// The points of one case that no faster (or equally fast) point beats in error.
std::vector<const Point*> paretoFront(std::vector<const Point*> points) {
  std::sort(points.begin(), points.end(), [](const Point* a, const Point* b) { return a->seconds < b->seconds; });
  std::vector<const Point*> front;
  double best = INFINITY;
  for (const Point* p : points)
    if (p->error < best) {
      front.push_back(p);
      best = p->error;
    }
  return front;
}

std::string svg(const std::vector<Case>& all, const std::vector<Point>& points) {
  const double panelW = 420, panelH = 340, left = 60, top = 40, plotW = 330, plotH = 230;
  const char* colours[] = {"#1b6ac9", "#d9480f", "#2b8a3e", "#862e9c", "#e67700", "#495057"};
  std::ostringstream out;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << panelW * all.size() << "' height='" << panelH
      << "' font-family='sans-serif' font-size='11'>\n";
  for (std::size_t c = 0; c < all.size(); ++c) {
    std::vector<const Point*> mine;
    for (const Point& p : points)
      if (p.caseName == all[c].name && std::isfinite(p.error) && p.error > 0 && p.seconds > 0) mine.push_back(&p);
    if (mine.empty()) continue;
    double t0 = INFINITY, t1 = 0, e0 = INFINITY, e1 = 0;
    for (const Point* p : mine) {
      t0 = std::min(t0, p->seconds), t1 = std::max(t1, p->seconds);
      e0 = std::min(e0, p->error), e1 = std::max(e1, p->error);
    }
    // Whole decades around the data on both log axes.
    const double lt0 = std::floor(std::log10(t0)), lt1 = std::ceil(std::log10(t1) + 1e-9);
    const double le0 = std::floor(std::log10(e0)), le1 = std::ceil(std::log10(e1) + 1e-9);
    const double ox = c * panelW + left;
    const auto X = [&](double t) { return ox + plotW * (std::log10(t) - lt0) / std::max(lt1 - lt0, 1.0); };
    const auto Y = [&](double e) { return top + plotH * (1 - (std::log10(e) - le0) / std::max(le1 - le0, 1.0)); };
    out << "<text x='" << ox << "' y='20' font-size='13' font-weight='bold'>" << all[c].name << "</text>\n";
    out << "<rect x='" << ox << "' y='" << top << "' width='" << plotW << "' height='" << plotH
        << "' fill='none' stroke='#888'/>\n";
    for (double d = lt0; d <= lt1 + 1e-9; d += 1)
      out << "<text x='" << X(std::pow(10, d)) << "' y='" << top + plotH + 14 << "' text-anchor='middle'>"
          << std::pow(10, d) << "</text>\n";
    for (double d = le0; d <= le1 + 1e-9; d += 1)
      out << "<text x='" << ox - 4 << "' y='" << Y(std::pow(10, d)) + 4 << "' text-anchor='end'>" << std::pow(10, d)
          << "</text>\n";
    out << "<text x='" << ox + plotW / 2 << "' y='" << top + plotH + 30 << "' text-anchor='middle'>wall time, s</text>\n";
    out << "<text x='" << ox - 45 << "' y='" << top + plotH / 2 << "' text-anchor='middle' transform='rotate(-90 "
        << ox - 45 << " " << top + plotH / 2 << ")'>" << all[c].errorName << "</text>\n";
    const std::vector<const Point*> front = paretoFront(mine);
    out << "<polyline fill='none' stroke='#000' stroke-dasharray='4 3' points='";
    for (const Point* p : front) out << X(p->seconds) << "," << Y(p->error) << " ";
    out << "'/>\n";
    std::map<std::string, int> family;
    for (const Point* p : mine) family.emplace(p->family, static_cast<int>(family.size()));
    for (const Point* p : mine) {
      const char* colour = colours[family[p->family] % 6];
      out << "<circle cx='" << X(p->seconds) << "' cy='" << Y(p->error) << "' r='4' fill='" << colour
          << "'><title>" << p->label << ": " << p->seconds << " s, " << p->error << "</title></circle>\n";
      if (p->isDefault)
        out << "<circle cx='" << X(p->seconds) << "' cy='" << Y(p->error) << "' r='8' fill='none' stroke='#000'/>\n";
    }
    double ly = top + 14;  // legend, top right inside the plot
    for (const auto& [name, k] : family) {
      out << "<circle cx='" << ox + plotW - 110 << "' cy='" << ly - 4 << "' r='4' fill='" << colours[k % 6]
          << "'/><text x='" << ox + plotW - 102 << "' y='" << ly << "'>" << name << "</text>\n";
      ly += 14;
    }
    out << "<text x='" << ox << "' y='" << top + plotH + 46 << "'>dashed: Pareto front; ringed: the scene's default</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  fibermps::keepLargeBuffersInHeap();
  std::filesystem::path outDir = "sweep";
  bool longRuns = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--long") == 0) longRuns = true;
    else if (std::strcmp(argv[k], "--out") == 0 && k + 1 < argc) outDir = argv[++k];
    else {
      std::fprintf(stderr, "usage: bench_sweep [--out DIR] [--long]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(outDir);
  const std::vector<Case> all = cases(longRuns);
  std::vector<Point> points;
  std::printf("%-10s %-18s %-52s %8s %9s %10s  %s\n", "case", "family", "setting", "steps", "wall s", "error",
              "status");
  for (const Case& c : all)
    for (const Setting& s : c.settings) {
      std::filesystem::path dir;
      const RunSummary run = testing::runSceneFile(testing::sceneFile(c.scene), plus(c.base, s.overrides), dir);
      Point p{c.name, s.family, s.label, s.isDefault, run.steps, run.wallSeconds, NAN, run.status};
      if (run.status == "ok") p.error = c.error(dir);
      std::filesystem::remove_all(dir);
      std::printf("%-10s %-18s %-52s %8ld %9.1f %10.4f  %s\n", p.caseName.c_str(), p.family.c_str(), p.label.c_str(),
                  p.steps, p.seconds, p.error, p.status.c_str());
      std::fflush(stdout);
      points.push_back(p);
    }
  std::ofstream csv(outDir / "sweep.csv");
  csv << "case,family,setting,default,steps,wall_seconds,error,status\n";
  for (const Point& p : points)
    csv << p.caseName << "," << p.family << ",\"" << p.label << "\"," << (p.isDefault ? 1 : 0) << "," << p.steps << ","
        << p.seconds << "," << p.error << "," << p.status << "\n";
  std::ofstream(outDir / "sweep.svg") << svg(all, points);
  for (const Case& c : all) {
    std::vector<const Point*> mine;
    for (const Point& p : points)
      if (p.caseName == c.name && std::isfinite(p.error)) mine.push_back(&p);
    std::printf("Pareto front of %s (%s):", c.name.c_str(), c.errorName.c_str());
    for (const Point* p : paretoFront(mine)) std::printf("  [%s: %.1f s, %.3g]", p->label.c_str(), p->seconds, p->error);
    std::printf("\n");
  }
  std::printf("wrote %s and %s\n", (outDir / "sweep.csv").c_str(), (outDir / "sweep.svg").c_str());
  return 0;
}
