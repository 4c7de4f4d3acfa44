#pragma once
// Helpers for validation tests and benchmarks that run a scene end to end, as a user would.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "app/Runner.h"
#include "scene/SceneLoader.h"

namespace fibermps::testing {

inline std::string sceneFile(const std::string& name) { return std::string(FIBERMPS_SCENES_DIR) + "/" + name; }

// Runs the scene into a fresh temporary folder; returns the summary. dir receives the folder.
// options: all but the folder and quiet (checkpoints, for example).
inline RunSummary runSceneFile(const std::string& scene, const std::vector<std::string>& overrides,
                               std::filesystem::path& dir, RunOptions options = {}) {
  static int counter = 0;
  dir = std::filesystem::temp_directory_path() /
        ("fibermps_run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  LoadedScene loaded = loadSceneFile(scene, overrides);
  RunSummary summary;
  if (!loaded.ok()) {
    summary.status = "invalid";
    summary.message = loaded.errors.front().line();
    return summary;
  }
  options.outputDir = dir.string();
  options.quiet = true;
  runScene(loaded, options, summary);
  return summary;
}

// A probe CSV as columns of numbers, by header name.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::vector<double> out;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name)
        for (const auto& row : rows) out.push_back(row[c]);
    return out;
  }
};

inline Csv readCsv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line, cell;
  if (std::getline(in, line)) {
    std::stringstream s(line);
    while (std::getline(s, cell, ',')) csv.header.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace fibermps::testing
