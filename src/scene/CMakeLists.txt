add_library(fibermps_scene
  FiberPlacement.cpp
  Geometry.cpp
  InflowFibers.cpp
  JsonNode.cpp
  SceneLoader.cpp
  SummaryJson.cpp)
target_link_libraries(fibermps_scene PUBLIC fibermps_mps fibermps_analysis PRIVATE nlohmann_json::nlohmann_json)
