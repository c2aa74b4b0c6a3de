#pragma once
// Gmsh's C API (gmshc.h), opened with dlopen on the first mesh job and kept for the process.
// Linking libgmsh would load it and the ~90 libraries it pulls in (OpenCASCADE, FLTK, ...) into
// every blastfdem process, ~0.19 s of CPU before main, also for gas models and calibration runs
// that mesh nothing. Each call checks Gmsh's error flag and throws std::runtime_error with its
// message (the mesh job wraps it in a blast::Error saying what it was doing).
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace blast::solid {

class GmshApi {
public:
  // Opens libgmsh on first use (throws blast::Error when it cannot).
  static const GmshApi &get();

  void initialize() const;
  void finalize() const;
  void setOption(const std::string &name, double value) const;
  void open(const std::string &path) const;

  void addModel(const std::string &name) const;
  int addPoint(double x, double y, double z, double size) const;
  int addLine(int start, int end) const;
  int addCircleArc(int start, int center, int end) const;
  int addCurveLoop(const std::vector<int> &curves) const;
  int addPlaneSurface(const std::vector<int> &loops) const;
  void synchronize() const;
  int addPhysicalGroup(int dim, const std::vector<int> &tags) const;
  void setPhysicalName(int dim, int tag, const std::string &name) const;
  [[nodiscard]] std::string physicalName(int dim, int tag) const;
  [[nodiscard]] std::vector<std::pair<int, int>> entities(int dim) const;
  [[nodiscard]] std::vector<std::pair<int, int>> physicalGroups(int dim) const;
  [[nodiscard]] std::vector<int> physicalGroupsForEntity(int dim, int tag) const;
  [[nodiscard]] std::vector<int> entitiesForPhysicalGroup(int dim, int tag) const;

  void generate(int dim) const;
  // All nodes: tags and x, y, z per node.
  void nodes(std::vector<std::size_t> &tags, std::vector<double> &coordinates) const;
  // Elements of a Gmsh type (1: 2-node line, 2: 3-node triangle) on entity `tag`: their node tags.
  [[nodiscard]] std::vector<std::size_t> elementNodes(int type, int tag) const;
  int addField(const std::string &type) const;
  void setFieldNumber(int field, const std::string &option, double value) const;
  void setFieldNumbers(int field, const std::string &option, const std::vector<double> &values) const;
  void setBackgroundField(int field) const;

  GmshApi(const GmshApi &) = delete;
  GmshApi &operator=(const GmshApi &) = delete;
  ~GmshApi();

private:
  GmshApi();
  struct Functions;
  void check(int error, const char *call) const;
  // The getters of tag lists share one shape: `call(&tags, &size, &error)` fills an array Gmsh owns.
  using TagListCall = std::function<void(int **, std::size_t *, int *)>;
  [[nodiscard]] std::vector<int> tagList(const TagListCall &call, const char *name) const;

  // The library stays loaded for the process (Gmsh's own static state is not meant to unload).
  void *handle_ = nullptr;
  std::unique_ptr<Functions> functions_; // the C functions resolved from handle_
};

} // namespace blast::solid
