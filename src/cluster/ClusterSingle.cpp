#include "cluster/Cluster.h"

namespace fibermps {

// Built without MPI: one process. Started by mpirun anyway, every rank would run every
// seed into the same folders, so it refuses instead.
Cluster::Cluster() {
  if (startedByLauncher())
    problem_ = "this fibermps was built without MPI (install libopenmpi-dev and rebuild), so it cannot "
               "share an ensemble between the ranks mpirun started; run `fibermps ensemble` without mpirun";
}

Cluster::~Cluster() = default;

std::vector<std::string> Cluster::gatherToRoot(const std::string& mine) const { return {mine}; }

long Cluster::sum(long mine) const { return mine; }

}  // namespace fibermps
