#pragma once
// Gmsh keeps one process-wide model: a session initialises it quietly, holds it for one mesh
// job and finalises it, so no Gmsh state outlives a call. Not for concurrent use from threads.
#include "GmshApi.h"

namespace blast::solid {

class GmshSession {
public:
  GmshSession() : gmsh_(GmshApi::get()) {
    gmsh_.initialize();
    gmsh_.setOption("General.Terminal", 0);
    gmsh_.setOption("General.Verbosity", 1);
  }
  ~GmshSession() {
    try {
      gmsh_.finalize();
    } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw; the mesh is taken
    }
  }
  GmshSession(const GmshSession &) = delete;
  GmshSession &operator=(const GmshSession &) = delete;
  [[nodiscard]] const GmshApi &gmsh() const { return gmsh_; }

private:
  const GmshApi &gmsh_;
};

} // namespace blast::solid
