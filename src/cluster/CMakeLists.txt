# The ranks of an ensemble: MPI when CMake found it (FIBERMPS_WITH_MPI), else one process.
if(FIBERMPS_HAVE_MPI)
  add_library(fibermps_cluster Cluster.h ClusterEnvironment.cpp ClusterMpi.cpp)
  target_link_libraries(fibermps_cluster PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fibermps_cluster PUBLIC FIBERMPS_HAVE_MPI=1)
else()
  add_library(fibermps_cluster Cluster.h ClusterEnvironment.cpp ClusterSingle.cpp)
endif()
target_include_directories(fibermps_cluster PUBLIC ${PROJECT_SOURCE_DIR}/src)
