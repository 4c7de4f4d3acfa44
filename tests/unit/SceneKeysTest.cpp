// The scene docs and the loader agree: every scalar key the loader reads from the shipped
// scenes is in a key table of scenes/README.md (a table after a "<!-- keys: PREFIX -->"
// line, whose rows name keys relative to PREFIX) with the loader's default and allowed
// values. The loader's own reads are the table in code (scene/SceneKey.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scene/SceneLoader.h"

namespace fibermps {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Without backticks and with single spaces.
std::string plain(const std::string& cell) {
  std::string out;
  for (char c : cell) {
    if (c == '`') continue;
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {  // row starts with '|'
    if (row[i] == '|' && row[i - 1] != '\\') {
      out.push_back(plain(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

struct DocumentedKey {
  std::string fallback, allowed;  // allowed empty: the table has no such column
  bool hasAllowed = false;
};

std::map<std::string, DocumentedKey> documentedKeys(const std::string& readme) {
  std::map<std::string, DocumentedKey> keys;
  std::stringstream in(readme);
  std::string line;
  while (std::getline(in, line)) {
    const std::string marker = "<!-- keys";
    if (line.rfind(marker, 0) != 0) continue;
    std::string prefix = line.substr(marker.size());  // ": fibers -->" or " -->"
    prefix = plain(prefix.substr(0, prefix.find("-->")));
    if (!prefix.empty() && prefix[0] == ':') prefix = plain(prefix.substr(1));
    if (!prefix.empty() && prefix[0] == ' ') prefix = prefix.substr(1);
    std::getline(in, line);
    const std::vector<std::string> header = cells(line);
    int key = -1, fallback = -1, allowed = -1;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "key") key = int(c);
      if (header[c] == "default") fallback = int(c);
      if (header[c] == "allowed" || header[c] == "range") allowed = int(c);
    }
    std::getline(in, line);  // |---|
    while (std::getline(in, line) && !line.empty() && line[0] == '|') {
      const std::vector<std::string> row = cells(line);
      if (key < 0 || fallback < 0 || int(row.size()) <= std::max({key, fallback, allowed})) continue;
      DocumentedKey d{row[fallback], allowed >= 0 ? row[allowed] : "", allowed >= 0};
      keys[prefix.empty() ? row[key] : prefix + "." + row[key]] = d;
    }
  }
  return keys;
}

}  // namespace

TEST(SceneKeys, EveryKeyTheShippedScenesReadIsDocumentedWithTheLoadersDefaultAndRange) {
  std::vector<SceneKey> keys;
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FIBERMPS_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    const LoadedScene loaded = loadSceneText(readText(entry.path()), {}, &keys);
    ASSERT_TRUE(loaded.ok()) << entry.path() << ": " << loaded.errors.front().line();
    ++scenes;
  }
  ASSERT_GT(scenes, 10);
  // The orientation model is in no shipped scene (it is an analysis a user adds).
  const LoadedScene withModel = loadSceneText(readText(std::filesystem::path(FIBERMPS_SCENES_DIR) / "straight_path_vf10.json"),
                                              {"analysis.orientation_model={\"closure\": \"none\"}"}, &keys);
  ASSERT_TRUE(withModel.ok()) << withModel.errors.front().line();
  // The sections every scene has hold 37 keys; with the optional ones the scenes read 59.
  EXPECT_GE(keys.size(), 59u);
  const auto documented = documentedKeys(readText(std::filesystem::path(FIBERMPS_SCENES_DIR) / "README.md"));
  for (const SceneKey& k : keys) {
    const auto d = documented.find(k.path);
    if (d == documented.end()) {
      ADD_FAILURE() << k.path << " (default " << k.fallback << ", allowed " << k.allowed
                    << ") is in no key table of scenes/README.md";
      continue;
    }
    EXPECT_EQ(d->second.fallback, k.fallback) << k.path << ": the default in scenes/README.md";
    if (d->second.hasAllowed) {
      EXPECT_EQ(d->second.allowed, k.allowed) << k.path << ": the range in scenes/README.md";
    }
  }
}

}  // namespace fibermps
