add_library(fibermps_core
  CellGrid.cpp
  HeapPolicy.cpp
  Jeffery.cpp
  Kernel.cpp
  Parallel.cpp
  ParticleSet.cpp
  StageTimers.cpp)
target_include_directories(fibermps_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fibermps_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
