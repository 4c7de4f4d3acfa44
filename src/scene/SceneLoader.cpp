#include "scene/SceneLoader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/FlowAnalysis.h"
#include "core/Jeffery.h"
#include "core/Kernel.h"
#include "linear/LinearSolver.h"
#include "scene/FiberPlacement.h"
#include "scene/JsonNode.h"

namespace fibermps {

using nlohmann::json;

const std::vector<std::string>& defaultOutputFields() {
  static const std::vector<std::string> fields = {"velocity", "pressure", "pnd",
                                                  "kind", "fiber_id", "free_surface"};
  return fields;
}

const std::vector<std::string>& knownOutputFields() {
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> all = defaultOutputFields();
    for (const char* f : {"shear_rate", "vorticity", "relative_speed", "a11", "a12", "orientation_angle"})
      all.push_back(f);
    return all;
  }();
  return fields;
}

namespace {

std::vector<std::pair<std::string, LinearSolverKind>> solverWords() {
  return {{"auto", LinearSolverKind::Auto},
          {"cg", LinearSolverKind::ConjugateGradient},
          {"cholmod", LinearSolverKind::Cholmod},
          {"amg", LinearSolverKind::Multigrid}};
}

// A scene's linear solver; "amg" only where the build has hypre.
LinearSolverKind solverChoice(JsonNode& node, const std::string& key, LinearSolverKind fallback) {
  const LinearSolverKind kind = node.choiceOf(key, fallback, solverWords());
  if (kind == LinearSolverKind::Multigrid && !multigridAvailable())
    node.error(key, "\"amg\" needs hypre, and this fibermps was built without it (install libhypre-dev and rebuild, "
                    "or choose \"auto\", \"cg\" or \"cholmod\")");
  return kind;
}

// --set a.b.0.c=value
void applyOverride(json& root, const std::string& assignment, SceneErrors& errors) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors.push_back({"--set " + assignment, "expected path=value, e.g. time.end=0.5"});
    return;
  }
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text, nullptr, false);
  } catch (const json::exception& e) {  // a number out of range (1e999) throws even so
    errors.push_back({"--set " + assignment, std::string("not a valid value: ") + e.what()});
    return;
  }
  if (value.is_discarded()) value = text;
  json* node = &root;
  std::stringstream parts(path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& name = keys[k];
    const bool last = k + 1 == keys.size();
    if (node->is_array()) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(name.c_str(), &end, 10);
      if (name.empty() || *end != '\0' || index >= node->size()) {
        errors.push_back({"--set " + path, "\"" + name + "\" is not an index of an array of " +
                                               std::to_string(node->size())});
        return;
      }
      node = &(*node)[index];
    } else {
      if (node->is_null()) *node = json::object();
      if (!node->is_object()) {
        errors.push_back({"--set " + path, "\"" + name + "\" goes into a value that is not an object"});
        return;
      }
      node = &(*node)[name];
    }
    if (last) *node = value;
  }
}

void readWalls(JsonNode& geometry, int defaultLayers, GeometrySpec& spec) {
  for (JsonNode& w : geometry.objects("walls", false)) {
    WallSpec wall;
    wall.path = w.path();
    wall.velocity = w.vector2("velocity", Vec2::Zero());
    wall.slip = w.flag("slip", false);
    wall.stroke = w.number("stroke", 0.0, Range::nonNegative());
    if (wall.stroke > 0 && wall.velocity.norm() == 0)
      w.error("stroke", "needs a non-zero \"velocity\" (the wall's outward motion)");
    const bool hasBox = w.has("box"), hasLine = w.has("polyline");
    if (hasBox == hasLine) {
      w.error("", "expected exactly one of \"box\" or \"polyline\"");
      w.objects("box", false);  // mark both keys as known
      w.objects("polyline", false);
      w.rejectUnknownKeys();
      continue;
    }
    if (hasBox) {
      wall.isBox = true;
      w.box("box", wall.lo, wall.hi);
    } else {
      wall.polyline = w.points("polyline", 2);
      wall.layers = static_cast<int>(w.integer("layers", defaultLayers, 1, 20, "ceil(re_over_l0)"));
      wall.onLeft = w.choice("side", "left", {"left", "right"}) == "left";
      for (std::size_t s = 0; s + 1 < wall.polyline.size(); ++s)
        if ((wall.polyline[s + 1] - wall.polyline[s]).norm() < 1e-12)
          w.error("polyline", "has two equal consecutive points (index " + std::to_string(s) + ")");
    }
    w.rejectUnknownKeys();
    spec.walls.push_back(wall);
  }
}

void readFluidBlocks(JsonNode& geometry, GeometrySpec& spec) {
  for (JsonNode& b : geometry.objects("fluid_blocks", true)) {
    FluidBlockSpec block;
    block.path = b.path();
    b.box("box", block.lo, block.hi);
    block.velocity = b.vector2("velocity", Vec2::Zero());
    std::vector<Vec2> rows;
    if (b.has("velocity_gradient")) rows = b.points("velocity_gradient", 2);
    if (rows.size() == 2) block.velocityGradient << rows[0].x(), rows[0].y(), rows[1].x(), rows[1].y();
    else if (!rows.empty()) b.error("velocity_gradient", "expected [[dux/dx, dux/dy], [duy/dx, duy/dy]]");
    b.rejectUnknownKeys();
    spec.fluidBlocks.push_back(block);
  }
}

void readPeriodic(JsonNode& geometry, double l0, GeometrySpec& spec) {
  JsonNode periodic = geometry.object("periodic");
  const char* axes[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    const std::optional<Vec2> range = periodic.optionalPair(axes[a]);
    if (!range) continue;
    spec.periodic[a] = true;
    spec.periodLo[a] = (*range)[0];
    spec.periodHi[a] = (*range)[1];
    const double cells = ((*range)[1] - (*range)[0]) / l0;
    if (l0 > 0 && std::abs(cells - std::round(cells)) > 1e-6)
      periodic.error(axes[a], "period " + formatNumber((*range)[1] - (*range)[0]) +
                                  " is not a whole number of particle spacings (" +
                                  formatNumber(cells) + " x l0)");
    else if (l0 > 0 && std::round(cells) < 4)
      periodic.error(axes[a], "period must span at least 4 particle spacings");
  }
  periodic.rejectUnknownKeys();
}

// A "name" that can name a file or a CSV cell: letters, digits, '_', '-' or '.'.
std::string readName(JsonNode& node, const std::string& note = "") {
  const std::string name = node.text("name");
  if (!name.empty() && !std::regex_match(name, std::regex("[A-Za-z0-9_.-]+")))
    node.error("name", "found \"" + name + "\", expected letters, digits, '_', '-' or '.'" + note);
  return name;
}

void readFibers(JsonNode& top, FiberSpec& spec) {
  std::optional<JsonNode> section = top.optionalObject("fibers");
  if (!section) return;
  JsonNode& fibers = *section;
  spec.present = true;
  const FiberSpec defaults;
  spec.density = fibers.number("density", defaults.density, Range::positive());
  spec.particlesPerFiber =
      static_cast<int>(fibers.integer("particles_per_fiber", defaults.particlesPerFiber, 2, 400));
  spec.friction = fibers.number("friction", defaults.friction, Range::nonNegative());
  spec.aspectRatio =
      fibers.number("aspect_ratio", spec.particlesPerFiber, Range{1.0, 1e300, false, false}, "particles_per_fiber");
  spec.rotation = fibers.choiceOf<FiberRotation>(
      "rotation", defaults.rotation, {{"jeffery", FiberRotation::Jeffery}, {"particle_fit", FiberRotation::ParticleFit}});
  // The particle fit has no r_e; a rigid fit to a line of particles in a linear flow is
  // Jeffery's r_e = infinity, which the analyses compare with.
  const bool jeffery = spec.rotation == FiberRotation::Jeffery;
  spec.equivalentAspectRatio = fibers.numberOrInfinite(
      "equivalent_aspect_ratio", jeffery ? cylinderEquivalentAspectRatio(spec.aspectRatio) : INFINITY,
      Range{1.0, 1e300, false, false}, jeffery ? "a cylinder's of aspect_ratio" : "\"infinite\" with particle_fit");
  if (!jeffery && !std::isinf(spec.equivalentAspectRatio))
    fibers.error("equivalent_aspect_ratio", "found " + formatNumber(spec.equivalentAspectRatio) +
                                                ", but rotation \"particle_fit\" turns a fiber by the fit to its own "
                                                "particles, where no r_e enters: give \"infinite\" or rotation \"jeffery\"");
  fibers.retired("hydrodynamic_lever", "fibers turn by Jeffery's equation with \"equivalent_aspect_ratio\"");
  spec.clearance = fibers.number("fluid_clearance", defaults.clearance, Range::closed(0.0, 0.8));
  for (JsonNode& f : fibers.objects("explicit", false)) {
    ExplicitFiberSpec fiber;
    fiber.path = f.path();
    fiber.centre = f.vector2("center", std::nullopt);
    fiber.angleDeg = f.number("angle_deg", 0.0, Range::closed(-360.0, 360.0));
    f.rejectUnknownKeys();
    spec.explicitFibers.push_back(fiber);
  }
  for (JsonNode& g : fibers.objects("generate", false)) {
    FiberGenerateSpec gen;
    gen.path = g.path();
    g.box("region", gen.lo, gen.hi);
    gen.volumeFraction = g.number("volume_fraction", std::nullopt, Range::leftOpen(0.0, 0.6));
    gen.orientation = g.choiceOf<FiberOrientation>(
        "orientation", FiberOrientation::Random,
        {{"random", FiberOrientation::Random}, {"fixed", FiberOrientation::Fixed}, {"flow", FiberOrientation::Flow}});
    gen.angleDeg = g.number("angle_deg", 0.0, Range::closed(-360.0, 360.0));
    g.rejectUnknownKeys();
    spec.generate.push_back(gen);
  }
  if (std::optional<JsonNode> section = fibers.optionalObject("inflow")) {
    JsonNode& in = *section;
    spec.inflow.enabled = true;
    spec.inflow.volumeFraction = in.number("volume_fraction", std::nullopt, Range::leftOpen(0.0, 0.6));
    spec.inflow.orientation = in.choiceOf<FiberOrientation>(
        "orientation", FiberOrientation::Flow,
        {{"flow", FiberOrientation::Flow}, {"random", FiberOrientation::Random}, {"fixed", FiberOrientation::Fixed}});
    spec.inflow.angleDeg = in.number("angle_deg", 0.0, Range::closed(-360.0, 360.0));
    in.rejectUnknownKeys();
  }
  if (spec.explicitFibers.empty() && spec.generate.empty() && !spec.inflow.enabled)
    fibers.error("", "expected \"explicit\", \"generate\" or \"inflow\" fibers (or leave the section out)");
  fibers.rejectUnknownKeys();
}

Scene readScene(const json& root, SceneErrors& errors, std::vector<SceneKey>* keys) {
  Scene scene;
  json resolved = json::object();
  JsonNode top(&root, "", &resolved, &errors, keys);

  scene.name = readName(top, " (it names the output folder)");
  scene.seed = static_cast<unsigned>(top.integer("seed", 1, 0, 4294967295L));

  JsonNode particles = top.object("particles");
  scene.spacing = particles.number("spacing", std::nullopt, Range::positive());
  scene.reOverL0 = particles.number("re_over_l0", 2.1, Range::closed(1.5, 4.0));
  particles.rejectUnknownKeys();
  const double l0 = scene.spacing;

  SolverSettings& s = scene.solver;
  const SolverSettings defaults;  // the one place the numbers' defaults are written (mps/Settings.h)
  JsonNode fluid = top.object("fluid");
  s.fluid.density = fluid.number("density", defaults.fluid.density, Range::positive());
  s.fluid.viscosity = fluid.number("viscosity", defaults.fluid.viscosity, Range::nonNegative());
  s.fluid.viscosityScheme = fluid.choiceOf<ViscosityScheme>(
      "viscosity_scheme", defaults.fluid.viscosityScheme,
      {{"auto", ViscosityScheme::Auto}, {"explicit", ViscosityScheme::Explicit}, {"implicit", ViscosityScheme::Implicit}});
  s.fluid.viscousTerm = fluid.choiceOf<ViscousTerm>("viscous_term", defaults.fluid.viscousTerm,
                                                     {{"laplacian", ViscousTerm::Laplacian}, {"stress", ViscousTerm::Stress}});
  if (s.fluid.viscousTerm == ViscousTerm::Stress && s.fluid.viscosityScheme != ViscosityScheme::Implicit)
    fluid.error("viscous_term", std::string("\"stress\" needs fluid.viscosity_scheme \"implicit\", found \"") +
                                    nameOf(s.fluid.viscosityScheme) + "\"");
  s.fluid.viscositySolver = solverChoice(fluid, "viscosity_solver", defaults.fluid.viscositySolver);
  s.fluid.stokesIterations = static_cast<int>(fluid.integer("stokes_iterations", defaults.fluid.stokesIterations, 0, 50));
  s.fluid.stokesRelaxation = fluid.number("stokes_relaxation", defaults.fluid.stokesRelaxation, Range::leftOpen(0.0, 2.0));
  s.fluid.stokesTolerance = fluid.number("stokes_tolerance", defaults.fluid.stokesTolerance, Range::open(0.0, 1.0));
  s.fluid.shifting = fluid.number("shifting", defaults.fluid.shifting, Range::closed(0.0, 10.0));
  fluid.rejectUnknownKeys();

  JsonNode geometry = top.object("geometry");
  const int defaultLayers = static_cast<int>(std::ceil(scene.reOverL0));
  readWalls(geometry, defaultLayers, scene.geometry);
  readFluidBlocks(geometry, scene.geometry);
  readPeriodic(geometry, l0, scene.geometry);
  if (geometry.has("domain"))
    scene.geometry.hasDomain = geometry.box("domain", scene.geometry.domainLo, scene.geometry.domainHi);
  else
    geometry.optionalPair("domain");  // null in the resolved scene: the automatic domain
  geometry.rejectUnknownKeys();

  s.gravity = top.vector2("gravity", Vec2::Zero());
  readFibers(top, scene.fibers);
  s.fiberDensity = scene.fibers.density;

  if (std::optional<JsonNode> section = top.optionalObject("inflow")) {
    JsonNode& inflow = *section;
    JsonNode piston = inflow.object("piston");
    WallSpec wall;
    wall.path = piston.path();
    wall.isBox = true;
    piston.box("box", wall.lo, wall.hi);
    piston.rejectUnknownKeys();
    const Vec2 direction = inflow.vector2("direction", std::nullopt);
    if (direction.norm() < 1e-12) inflow.error("direction", "expected a non-zero vector [dx, dy]");
    s.inflow.direction = direction.norm() > 0 ? Vec2(direction.normalized()) : Vec2(1, 0);
    s.inflow.speed = inflow.number("speed", std::nullopt, Range::positive());
    s.inflow.enabled = true;
    wall.velocity = s.inflow.speed * s.inflow.direction;
    scene.geometry.pistonWall = static_cast<int>(scene.geometry.walls.size());
    scene.geometry.walls.push_back(wall);
    inflow.rejectUnknownKeys();
  }

  if (scene.fibers.inflow.enabled && !s.inflow.enabled)
    top.error("fibers.inflow", "fibers can enter only with the resin: the scene has no \"inflow\" section");

  JsonNode time = top.object("time");
  s.time.end = time.number("end", std::nullopt, Range::positive());
  s.time.courant = time.number("courant", defaults.time.courant, Range::leftOpen(0.0, 1.0));
  // A run shorter than the default bound takes its end time as the bound; a dt_max set
  // above time.end is refused below.
  const double dtMaxDefault = s.time.end > 0.0 ? std::min(defaults.time.dtMax, s.time.end) : defaults.time.dtMax;
  s.time.dtMax = time.number("dt_max", dtMaxDefault, Range::positive());
  s.time.diffusionNumber = time.number("diffusion_number", defaults.time.diffusionNumber, Range::leftOpen(0.0, 0.5));
  scene.fill.stopWhenFull = time.flag("stop_when_full", false);
  if (scene.fill.stopWhenFull && !s.inflow.enabled)
    time.error("stop_when_full", "only a scene with an \"inflow\" section fills a cavity");
  time.rejectUnknownKeys();

  JsonNode pressure = top.object("pressure");
  PressureSettings& p = s.pressure;
  p.solver = solverChoice(pressure, "solver", defaults.pressure.solver);
  p.gradient = pressure.choiceOf<PressureGradient>(
      "gradient", defaults.pressure.gradient,
      {{"minimum", PressureGradient::Minimum}, {"corrected", PressureGradient::Corrected}});
  p.surface = pressure.choiceOf<SurfacePressure>(
      "surface", defaults.pressure.surface,
      {{"particles", SurfacePressure::AtParticles}, {"extrapolated", SurfacePressure::Extrapolated}});
  p.tolerance = pressure.number("tolerance", defaults.pressure.tolerance, Range::open(0.0, 1.0));
  p.maxIterations = static_cast<int>(pressure.integer("max_iterations", defaults.pressure.maxIterations, 1, 1000000));
  p.freeSurfaceBeta = pressure.number("free_surface_beta", defaults.pressure.freeSurfaceBeta, Range::open(0.0, 1.0));
  p.surfaceNeighbourRatio = pressure.number("surface_neighbour_ratio", defaults.pressure.surfaceNeighbourRatio, Range::closed(0.0, 1.0));
  p.surfaceAsymmetry = pressure.number("surface_asymmetry", defaults.pressure.surfaceAsymmetry, Range::closed(0.0, 1.0));
  p.surfaceBetaDepleted = pressure.number("surface_beta_depleted", defaults.pressure.surfaceBetaDepleted, Range::closed(0.0, 1.0));
  p.maxCorrection = pressure.number("max_correction", defaults.pressure.maxCorrection, Range::closed(0.0, 10.0));
  p.compressibility = pressure.number("compressibility", defaults.pressure.compressibility, Range::nonNegative());
  p.source = pressure.choiceOf<PressureSource>("source", defaults.pressure.source,
                                               {{"mixed", PressureSource::Mixed}, {"pnd", PressureSource::NumberDensity}});
  p.pndRelaxation = pressure.number("pnd_relaxation", defaults.pressure.pndRelaxation, Range::closed(0.0, 1.0));
  p.clampNegative = pressure.flag("clamp_negative", defaults.pressure.clampNegative);
  pressure.rejectUnknownKeys();

  JsonNode collision = top.object("collision");
  s.collision.distanceRatio = collision.number("distance_ratio", defaults.collision.distanceRatio, Range{0.0, 1.0, false, true});
  s.collision.restitution = collision.number("restitution", defaults.collision.restitution, Range::closed(0.0, 1.0));
  collision.rejectUnknownKeys();

  JsonNode stability = top.object("stability");
  s.stability.maxPndRatio = stability.number("max_pnd_ratio", defaults.stability.maxPndRatio, Range{1.0, 1e300, true, false});
  s.stability.maxLostShare = stability.number("max_lost_share", defaults.stability.maxLostShare, Range::closed(0.0, 1.0));
  stability.rejectUnknownKeys();

  JsonNode output = top.object("output");
  const double end = s.time.end > 0 ? s.time.end : 1.0;
  scene.output.every = output.number("every", end / 50.0, Range::positive(), "time.end / 50");
  scene.output.fields = output.texts("fields", defaultOutputFields(), knownOutputFields());
  output.rejectUnknownKeys();

  JsonNode analysis = top.object("analysis");
  for (JsonNode& probe : analysis.objects("probes", false)) {
    LineProbeSpec spec;
    spec.name = readName(probe);
    for (const LineProbeSpec& other : scene.probes)
      if (other.name == spec.name) probe.error("name", "\"" + spec.name + "\" is used by another probe");
    const std::vector<Vec2> line = probe.points("line", 2);
    if (line.size() == 2 && (line[1] - line[0]).norm() > 0) {
      spec.from = line[0];
      spec.to = line[1];
    } else if (!line.empty()) {
      probe.error("line", "expected two distinct points [[x0, y0], [x1, y1]]");
    }
    spec.velocity = probe.choice("quantity", "velocity", {"velocity", "pressure"}) == "velocity";
    const Vec2 window = probe.vector2("window", std::nullopt);
    spec.start = window[0];
    spec.end = window[1];
    if (!(window[0] >= 0 && window[1] >= window[0] && window[1] <= s.time.end))
      probe.error("window", "expected [start, end] with 0 <= start <= end <= time.end");
    const double length = (spec.to - spec.from).norm();
    const long defaultBins = l0 > 0 ? std::max(1L, std::lround(length / l0)) : 1L;
    spec.bins = static_cast<int>(probe.integer("bins", defaultBins, 1, 100000, "length / l0"));
    spec.halfWidth = probe.number("half_width", 0.5 * l0, Range::positive(), "l0 / 2");
    probe.rejectUnknownKeys();
    scene.probes.push_back(spec);
  }
  for (JsonNode& region : analysis.objects("regions", false)) {
    const std::string name = readName(region);
    Vec2 lo, hi;
    if (region.box("box", lo, hi)) {
      // Rectangles of the same name make one region (a skin above and below the core).
      auto& regions = scene.orientation.regions;
      auto same = std::find_if(regions.begin(), regions.end(), [&](const OrientationRegion& r) { return r.name == name; });
      if (same == regions.end()) same = regions.insert(regions.end(), OrientationRegion{name, {}});
      same->boxes.push_back({lo, hi});
    }
    region.rejectUnknownKeys();
  }
  if (!scene.orientation.regions.empty() || analysis.has("orientation_at"))
    scene.orientation.times =
        analysis.numbers("orientation_at", {s.time.end}, Range::closed(0.0, std::max(s.time.end, 0.0)));
  if (!scene.orientation.times.empty() && scene.orientation.regions.empty())
    analysis.error("orientation_at", "there are no \"regions\" to take orientation statistics in");
  for (JsonNode& event : analysis.objects("fill_events", false)) {
    FillEventSpec e;
    e.name = event.text("name");
    for (const FillEventSpec& other : scene.fill.events)
      if (other.name == e.name) event.error("name", "\"" + e.name + "\" is used by another fill event");
    event.box("box", e.lo, e.hi);
    e.whenFull = event.choice("when", "reached", {"reached", "full"}) == "full";
    event.rejectUnknownKeys();
    scene.fill.events.push_back(e);
  }
  if (std::optional<JsonNode> jeffery = analysis.optionalObject("jeffery")) {
    scene.jeffery.enabled = true;
    scene.jeffery.shearRate = jeffery->number("shear_rate", std::nullopt, Range::positive());
    jeffery->rejectUnknownKeys();
    if (!scene.fibers.present) analysis.error("jeffery", "needs fibers (the scene has no \"fibers\" section)");
  }
  if (std::optional<JsonNode> section = analysis.optionalObject("orientation_model")) {
    JsonNode& m = *section;
    OrientationModelSpec& spec = scene.orientationModel;
    spec.enabled = true;
    // Jeffery's r_e of the model: the fibers' own by default.
    if (!scene.fibers.present && !m.has("aspect_ratio"))
      m.error("aspect_ratio", "missing: the scene has no fibers whose equivalent_aspect_ratio it could take");
    spec.aspectRatio = m.numberOrInfinite("aspect_ratio", scene.fibers.equivalentAspectRatio,
                                          Range{1.0, 1e300, false, false}, "fibers.equivalent_aspect_ratio");
    spec.interaction = m.numbers("interaction", {0.0}, Range::closed(0.0, 1.0));
    if (spec.interaction.empty()) m.error("interaction", "expected at least one C_I, e.g. [0, 0.002, 0.01]");
    spec.cells = static_cast<int>(m.integer("cells", 120, 12, 1440));
    const std::string initial =
        m.choice("initial", scene.fibers.inflow.enabled ? "inlet" : "isotropic", {"isotropic", "aligned", "inlet"},
                 "\"inlet\" with fibers.inflow, else \"isotropic\"");
    spec.angleDeg = m.number("angle_deg", 0.0, Range::closed(-360.0, 360.0));
    spec.initial = initial == "aligned" ? ModelStart::Aligned : ModelStart::Isotropic;
    spec.closure = m.choiceOf<ModelClosure>(
        "closure", ModelClosure::None,
        {{"none", ModelClosure::None}, {"quadratic", ModelClosure::Quadratic}, {"hybrid", ModelClosure::Hybrid}});
    if (initial == "inlet") {
      // The inflow fibers' orientation: random is isotropic, the others aligned.
      const InflowFiberSpec& in = scene.fibers.inflow;
      if (!in.enabled) m.error("initial", "\"inlet\" takes the orientation of fibers.inflow, which the scene has not");
      spec.initial = in.orientation == FiberOrientation::Random ? ModelStart::Isotropic : ModelStart::Aligned;
      const Vec2 d = s.inflow.direction;
      spec.angleDeg = in.orientation == FiberOrientation::Fixed ? in.angleDeg : std::atan2(d.y(), d.x()) * 180.0 / M_PI;
    }
    m.rejectUnknownKeys();
  }
  for (const std::string& field : scene.output.fields) {
    if (isOrientationModelField(field) && !scene.orientationModel.enabled)
      output.error("fields", "\"" + field + "\" is a field of the orientation model: add analysis.orientation_model");
    if (field == "relative_speed" && !s.inflow.enabled)
      output.error("fields", "\"relative_speed\" is the speed over the injection speed: the scene has no \"inflow\"");
  }
  analysis.rejectUnknownKeys();

  top.rejectUnknownKeys();

  if (s.time.end > 0 && s.time.dtMax > s.time.end)
    errors.push_back({"time.dt_max", "found " + formatNumber(s.time.dtMax) +
                                         ", expected at most time.end = " + formatNumber(s.time.end)});
  scene.resolvedJson = resolved.dump(2);
  return scene;
}

}  // namespace

LoadedScene loadSceneText(const std::string& text, const std::vector<std::string>& overrides,
                          std::vector<SceneKey>* keys) {
  LoadedScene loaded;
  json root;
  try {  // a number out of range (1e999) throws even without exceptions asked for
    root = json::parse(text, nullptr, false, /*ignore_comments=*/true);
    if (root.is_discarded()) {
      const json reparsed = json::parse(text, nullptr, true, true);  // throws the reason
      (void)reparsed;
    }
  } catch (const json::exception& e) {
    loaded.errors.push_back({"", std::string("not valid JSON: ") + e.what()});
    return loaded;
  }
  if (!root.is_object()) {
    loaded.errors.push_back({"", "expected a JSON object at the top level"});
    return loaded;
  }
  for (const std::string& o : overrides) applyOverride(root, o, loaded.errors);
  if (!loaded.errors.empty()) return loaded;
  loaded.scene = readScene(root, loaded.errors, keys);
  if (!loaded.errors.empty()) return loaded;
  loaded.geometry = buildGeometry(loaded.scene.geometry, loaded.scene.spacing, loaded.errors);
  if (!loaded.errors.empty() && !loaded.scene.geometry.fluidBlocks.empty() &&
      loaded.geometry.particles.count(ParticleKind::Fluid) == 0) {
    // Not one fluid particle at this spacing: every block and wall would say it holds none,
    // and the cause is the spacing. One error for them all; other problems stay.
    double widest = 0.0;
    for (const FluidBlockSpec& b : loaded.scene.geometry.fluidBlocks) widest = std::max(widest, (b.hi - b.lo).minCoeff());
    SceneErrors kept = {{"particles.spacing", "found " + formatNumber(loaded.scene.spacing) +
                                                  ", at which no fluid block holds a particle (the widest is " +
                                                  formatNumber(widest) + " m across)"}};
    for (const SceneError& e : loaded.errors)
      if (e.message.find("holds no") == std::string::npos) kept.push_back(e);
    loaded.errors = kept;
    return loaded;
  }
  loaded.scene.solver.inflow.pistonIds = loaded.geometry.pistonIds;
  const std::vector<WallSpec>& walls = loaded.scene.geometry.walls;
  for (std::size_t w = 0; w < walls.size(); ++w)
    if (walls[w].stroke > 0)
      loaded.scene.solver.reciprocatingWalls.push_back(
          {loaded.geometry.wallIds[w], walls[w].velocity, walls[w].stroke});
  if (loaded.scene.fibers.present) {
    loaded.geometry.fibers = placeFibers(loaded.scene, loaded.geometry, loaded.errors);
    loaded.geometry.wallSlabs = wallSlabs(loaded.scene.geometry, loaded.scene.spacing);
  }
  return loaded;
}

LoadedScene loadSceneFile(const std::string& path, const std::vector<std::string>& overrides,
                          std::vector<SceneKey>* keys) {
  std::ifstream in(path);
  if (!in) {
    LoadedScene loaded;
    loaded.errors.push_back({"", "cannot open scene file " + path});
    return loaded;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return loadSceneText(buffer.str(), overrides, keys);
}

}  // namespace fibermps
