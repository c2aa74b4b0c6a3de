#pragma once
// Gmsh keeps one process-wide model: a session initialises it quietly, holds it for one mesh
// job and finalises it, so no Gmsh state outlives a call. Not for concurrent use from threads.
// Gmsh also sets the process's OpenMP thread count to its General.NumThreads (1) when it starts:
// the session puts the count back, or every solid meshed by Gmsh would run on one thread.
#include "GmshApi.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blast::solid {

class GmshSession {
public:
  GmshSession() : gmsh_(GmshApi::get()) {
#ifdef _OPENMP
    threads_ = omp_get_max_threads();
#endif
    gmsh_.initialize();
    gmsh_.setOption("General.Terminal", 0);
    gmsh_.setOption("General.Verbosity", 1);
  }
  ~GmshSession() {
    try {
      gmsh_.finalize();
    } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw; the mesh is taken
    }
#ifdef _OPENMP
    omp_set_num_threads(threads_);
#endif
  }
  GmshSession(const GmshSession &) = delete;
  GmshSession &operator=(const GmshSession &) = delete;
  [[nodiscard]] const GmshApi &gmsh() const {
    return gmsh_;
  }

private:
  const GmshApi &gmsh_;
  int threads_ = 1; // OpenMP's count before Gmsh started
};

} // namespace blast::solid
