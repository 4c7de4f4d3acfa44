add_library(fibermps_io
  AtomicFile.cpp
  CheckpointFile.cpp
  FiberFrameWriter.cpp
  FrameWriter.cpp
  VtpSeries.cpp)
target_link_libraries(fibermps_io PUBLIC fibermps_core PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS fibermps_io MODULES ${VTK_LIBRARIES})
