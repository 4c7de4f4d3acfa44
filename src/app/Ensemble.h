#pragma once
// Seed ensembles (paper 4.3 averages 25 runs): `fibermps ensemble` runs one scene with
// seeds seed0, seed0 + 1, ... as separate processes (a run that fails or crashes does not
// take the others with it), each into DIR/seed_<S> with its log beside it, then merges
// their orientation statistics; `fibermps merge` does the merge for runs made elsewhere.
#include <string>
#include <vector>

namespace fibermps {

struct EnsembleOptions {
  std::string scenePath;
  std::vector<std::string> overrides;
  int runs = 1;
  int jobs = 0;          // 0: the number of cores
  int threads = 0;       // per run; 0: the cores shared between the jobs
  long seed0 = -1;       // -1: the scene's seed
  std::string outputDir; // default out/<scene name>_ensemble
  double checkpointEvery = 0.0;  // > 0: each run writes its checkpoint this often (resume it by hand)
};

// Exit code: 0 when every run and the merge succeeded, 1 otherwise (the merge of the
// runs that succeeded is still written), 2 for an invalid scene (nothing is run).
int runEnsemble(const EnsembleOptions& options);

// Merges DIR/orientation.csv of each run directory into outputCsv and prints the table.
// Exit code 0, or 1 when no directory had statistics (the unreadable ones are named).
int mergeRunDirectories(const std::vector<std::string>& dirs, const std::string& outputCsv);

}  // namespace fibermps
