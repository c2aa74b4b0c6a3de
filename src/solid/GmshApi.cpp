#include "GmshApi.h"

#include "blast/core/Error.h"

#include <dlfcn.h>
#include <gmshc.h>

#include <functional>
#include <stdexcept>

namespace blast::solid {

// The C functions used, each once: the pointers below and their lookups are made from this list.
#define BLAST_GMSH_FUNCTIONS(X)                                                                              \
  X(gmshInitialize)                                                                                          \
  X(gmshFinalize)                                                                                            \
  X(gmshOpen)                                                                                                \
  X(gmshOptionSetNumber)                                                                                     \
  X(gmshModelAdd)                                                                                            \
  X(gmshModelGeoAddPoint)                                                                                    \
  X(gmshModelGeoAddLine)                                                                                     \
  X(gmshModelGeoAddCircleArc)                                                                                \
  X(gmshModelGeoAddCurveLoop)                                                                                \
  X(gmshModelGeoAddPlaneSurface)                                                                             \
  X(gmshModelGeoSynchronize)                                                                                 \
  X(gmshModelAddPhysicalGroup)                                                                               \
  X(gmshModelSetPhysicalName)                                                                                \
  X(gmshModelGetPhysicalName)                                                                                \
  X(gmshModelGetEntities)                                                                                    \
  X(gmshModelGetPhysicalGroups)                                                                              \
  X(gmshModelGetPhysicalGroupsForEntity)                                                                     \
  X(gmshModelGetEntitiesForPhysicalGroup)                                                                    \
  X(gmshModelMeshGenerate)                                                                                   \
  X(gmshModelMeshGetNodes)                                                                                   \
  X(gmshModelMeshGetElementsByType)                                                                          \
  X(gmshModelMeshFieldAdd)                                                                                   \
  X(gmshModelMeshFieldSetNumber)                                                                             \
  X(gmshModelMeshFieldSetNumbers)                                                                            \
  X(gmshModelMeshFieldSetAsBackgroundMesh)                                                                   \
  X(gmshFree)                                                                                                \
  X(gmshLoggerGetLastError)

// Each pointer has the type of its declaration in gmshc.h (decltype: no link dependency).
struct GmshApi::Functions {
// NOLINTNEXTLINE(bugprone-macro-parentheses): the argument names a member, it is no expression
#define BLAST_GMSH_MEMBER(name) decltype(&::name) name = nullptr;
  BLAST_GMSH_FUNCTIONS(BLAST_GMSH_MEMBER)
#undef BLAST_GMSH_MEMBER
};

namespace {
template <class Function> void resolve(void *handle, Function &function, const char *name) {
  void *symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    throw Error(std::string("mesh: the Gmsh library has no ") + name + " (a Gmsh older than 4.8?)");
  }
  function = reinterpret_cast<Function>(symbol);
}
} // namespace

const GmshApi &GmshApi::get() {
  static const GmshApi api;
  return api;
}

GmshApi::GmshApi() : functions_(std::make_unique<Functions>()) {
  handle_ = dlopen(BLAST_GMSH_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char *why = dlerror();
    throw Error(std::string("mesh: cannot load the Gmsh library " BLAST_GMSH_LIBRARY ": ") +
                (why != nullptr ? why : "unknown reason") + " (on Debian: apt-get install libgmsh-dev)");
  }
  Functions &f = *functions_;
#define BLAST_GMSH_RESOLVE(name) resolve(handle_, f.name, #name);
  BLAST_GMSH_FUNCTIONS(BLAST_GMSH_RESOLVE)
#undef BLAST_GMSH_RESOLVE
}

GmshApi::~GmshApi() = default;

void GmshApi::check(int error, const char *call) const {
  if (error == 0) {
    return;
  }
  char *text = nullptr;
  int ignored = 0;
  functions_->gmshLoggerGetLastError(&text, &ignored);
  std::string message = text != nullptr ? text : "";
  if (text != nullptr) {
    functions_->gmshFree(text);
  }
  // Not a blast::Error: the mesh job that called wraps it with what it was doing.
  throw std::runtime_error(std::string(call) + (message.empty() ? "" : ": " + message));
}

namespace {
// Gmsh returns arrays it allocated; copy them and give them back.
template <class T> std::vector<T> taken(T *data, std::size_t size, decltype(&::gmshFree) release) {
  std::vector<T> out(data, data + size);
  release(data);
  return out;
}
std::vector<std::pair<int, int>> pairs(const std::vector<int> &flat) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) {
    out.emplace_back(flat[i], flat[i + 1]);
  }
  return out;
}
} // namespace

std::vector<int> GmshApi::tagList(const TagListCall &call, const char *name) const {
  int error = 0;
  int *tags = nullptr;
  std::size_t size = 0;
  call(&tags, &size, &error);
  check(error, name);
  return taken(tags, size, functions_->gmshFree);
}

void GmshApi::initialize() const {
  int error = 0;
  functions_->gmshInitialize(0, nullptr, 0, &error);
  check(error, "initialize");
}
void GmshApi::finalize() const {
  int error = 0;
  functions_->gmshFinalize(&error);
  check(error, "finalize");
}
void GmshApi::setOption(const std::string &name, double value) const {
  int error = 0;
  functions_->gmshOptionSetNumber(name.c_str(), value, &error);
  check(error, "option::setNumber");
}
void GmshApi::open(const std::string &path) const {
  int error = 0;
  functions_->gmshOpen(path.c_str(), &error);
  check(error, "open");
}
void GmshApi::addModel(const std::string &name) const {
  int error = 0;
  functions_->gmshModelAdd(name.c_str(), &error);
  check(error, "model::add");
}
int GmshApi::addPoint(double x, double y, double z, double size) const {
  int error = 0;
  const int tag = functions_->gmshModelGeoAddPoint(x, y, z, size, -1, &error);
  check(error, "geo::addPoint");
  return tag;
}
int GmshApi::addLine(int start, int end) const {
  int error = 0;
  const int tag = functions_->gmshModelGeoAddLine(start, end, -1, &error);
  check(error, "geo::addLine");
  return tag;
}
int GmshApi::addCircleArc(int start, int center, int end) const {
  int error = 0;
  const int tag = functions_->gmshModelGeoAddCircleArc(start, center, end, -1, 0.0, 0.0, 0.0, &error);
  check(error, "geo::addCircleArc");
  return tag;
}
int GmshApi::addCurveLoop(const std::vector<int> &curves) const {
  int error = 0;
  std::vector<int> copy = curves;
  const int tag = functions_->gmshModelGeoAddCurveLoop(copy.data(), copy.size(), -1, 0, &error);
  check(error, "geo::addCurveLoop");
  return tag;
}
int GmshApi::addPlaneSurface(const std::vector<int> &loops) const {
  int error = 0;
  std::vector<int> copy = loops;
  const int tag = functions_->gmshModelGeoAddPlaneSurface(copy.data(), copy.size(), -1, &error);
  check(error, "geo::addPlaneSurface");
  return tag;
}
void GmshApi::synchronize() const {
  int error = 0;
  functions_->gmshModelGeoSynchronize(&error);
  check(error, "geo::synchronize");
}
int GmshApi::addPhysicalGroup(int dim, const std::vector<int> &tags) const {
  int error = 0;
  std::vector<int> copy = tags;
  const int tag = functions_->gmshModelAddPhysicalGroup(dim, copy.data(), copy.size(), -1, &error);
  check(error, "model::addPhysicalGroup");
  return tag;
}
void GmshApi::setPhysicalName(int dim, int tag, const std::string &name) const {
  int error = 0;
  functions_->gmshModelSetPhysicalName(dim, tag, name.c_str(), &error);
  check(error, "model::setPhysicalName");
}
std::string GmshApi::physicalName(int dim, int tag) const {
  int error = 0;
  char *name = nullptr;
  functions_->gmshModelGetPhysicalName(dim, tag, &name, &error);
  check(error, "model::getPhysicalName");
  std::string out = name != nullptr ? name : "";
  if (name != nullptr) {
    functions_->gmshFree(name);
  }
  return out;
}
std::vector<std::pair<int, int>> GmshApi::entities(int dim) const {
  return pairs(tagList([&](int **tags, std::size_t *size,
                           int *error) { functions_->gmshModelGetEntities(tags, size, dim, error); },
                       "model::getEntities"));
}
std::vector<std::pair<int, int>> GmshApi::physicalGroups(int dim) const {
  return pairs(tagList([&](int **tags, std::size_t *size,
                           int *error) { functions_->gmshModelGetPhysicalGroups(tags, size, dim, error); },
                       "model::getPhysicalGroups"));
}
std::vector<int> GmshApi::physicalGroupsForEntity(int dim, int tag) const {
  return tagList(
      [&](int **tags, std::size_t *size, int *error) {
        functions_->gmshModelGetPhysicalGroupsForEntity(dim, tag, tags, size, error);
      },
      "model::getPhysicalGroupsForEntity");
}
std::vector<int> GmshApi::entitiesForPhysicalGroup(int dim, int tag) const {
  return tagList(
      [&](int **tags, std::size_t *size, int *error) {
        functions_->gmshModelGetEntitiesForPhysicalGroup(dim, tag, tags, size, error);
      },
      "model::getEntitiesForPhysicalGroup");
}
void GmshApi::generate(int dim) const {
  int error = 0;
  functions_->gmshModelMeshGenerate(dim, &error);
  check(error, "mesh::generate");
}
void GmshApi::nodes(std::vector<std::size_t> &tags, std::vector<double> &coordinates) const {
  int error = 0;
  std::size_t *nodeTags = nullptr;
  double *coords = nullptr;
  double *parametric = nullptr;
  std::size_t tagCount = 0, coordCount = 0, parametricCount = 0;
  functions_->gmshModelMeshGetNodes(&nodeTags, &tagCount, &coords, &coordCount, &parametric, &parametricCount,
                                    -1, -1, 0, 0, &error);
  check(error, "mesh::getNodes");
  tags = taken(nodeTags, tagCount, functions_->gmshFree);
  coordinates = taken(coords, coordCount, functions_->gmshFree);
  if (parametric != nullptr) {
    functions_->gmshFree(parametric);
  }
}
std::vector<std::size_t> GmshApi::elementNodes(int type, int tag) const {
  int error = 0;
  std::size_t *elementTags = nullptr;
  std::size_t *nodeTags = nullptr;
  std::size_t elementCount = 0, nodeCount = 0;
  functions_->gmshModelMeshGetElementsByType(type, &elementTags, &elementCount, &nodeTags, &nodeCount, tag, 0,
                                             1, &error);
  check(error, "mesh::getElementsByType");
  if (elementTags != nullptr) {
    functions_->gmshFree(elementTags);
  }
  return taken(nodeTags, nodeCount, functions_->gmshFree);
}
int GmshApi::addField(const std::string &type) const {
  int error = 0;
  const int tag = functions_->gmshModelMeshFieldAdd(type.c_str(), -1, &error);
  check(error, "mesh::field::add");
  return tag;
}
void GmshApi::setFieldNumber(int field, const std::string &option, double value) const {
  int error = 0;
  functions_->gmshModelMeshFieldSetNumber(field, option.c_str(), value, &error);
  check(error, "mesh::field::setNumber");
}
void GmshApi::setFieldNumbers(int field, const std::string &option, const std::vector<double> &values) const {
  int error = 0;
  std::vector<double> copy = values;
  functions_->gmshModelMeshFieldSetNumbers(field, option.c_str(), copy.data(), copy.size(), &error);
  check(error, "mesh::field::setNumbers");
}
void GmshApi::setBackgroundField(int field) const {
  int error = 0;
  functions_->gmshModelMeshFieldSetAsBackgroundMesh(field, &error);
  check(error, "mesh::field::setAsBackgroundMesh");
}

} // namespace blast::solid
