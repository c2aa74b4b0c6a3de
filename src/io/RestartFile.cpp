#include "blast/io/RestartFile.h"

#include "blast/core/Error.h"

#include <fcntl.h>
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace blast::io {
namespace {
constexpr const char *kElementSize = "element_size";

void check(int status, const std::string &path, const std::string &what) {
  if (status != NC_NOERR) {
    throw Error(path + ": netCDF error while " + what + ": " + nc_strerror(status));
  }
}

// Makes the renamed file's data durable before it replaces the previous restart file.
void syncFile(const std::string &path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) {
      ::close(fd);
    }
    throw Error(path + ": could not sync the restart file to disk");
  }
  ::close(fd);
}
} // namespace

RestartWriter::Entry &RestartWriter::add(const std::string &name, Kind kind) {
  if (std::any_of(entries_.begin(), entries_.end(), [&](const Entry &e) { return e.name == name; })) {
    throw Error("restart file: entry '" + name + "' written twice");
  }
  Entry &entry = entries_.emplace_back();
  entry.name = name;
  entry.kind = kind;
  return entry;
}

void RestartWriter::put(const std::string &name, std::span<const double> values) {
  add(name, Kind::Real).reals.assign(values.begin(), values.end());
}

void RestartWriter::putIntegers(const std::string &name, std::span<const std::int64_t> values) {
  add(name, Kind::Integer).integers.assign(values.begin(), values.end());
}

void RestartWriter::putText(const std::string &name, const std::string &text) {
  Entry &entry = add(name, Kind::Bytes);
  entry.bytes.assign(text.begin(), text.end());
  entry.elementSize = 1;
}

void RestartWriter::putBytes(const std::string &name, std::vector<char> bytes, std::size_t elementSize) {
  Entry &entry = add(name, Kind::Bytes);
  entry.bytes = std::move(bytes);
  entry.elementSize = elementSize;
}

void RestartWriter::commit(const std::string &path) const {
  const std::string temporary = path + ".tmp";
  int ncid = -1;
  check(nc_create(temporary.c_str(), NC_CLOBBER | NC_64BIT_DATA, &ncid), temporary, "creating the file");
  try {
    std::vector<int> ids;
    for (const auto &entry : entries_) {
      const std::size_t count = entry.kind == Kind::Real      ? entry.reals.size()
                                : entry.kind == Kind::Integer ? entry.integers.size()
                                                              : entry.bytes.size();
      int dim = -1;
      // A zero-length dimension would be the unlimited one: empty entries get one unused slot.
      check(nc_def_dim(ncid, (entry.name + ".n").c_str(), std::max<std::size_t>(count, 1), &dim), temporary,
            "defining " + entry.name);
      const nc_type type = entry.kind == Kind::Real      ? NC_DOUBLE
                           : entry.kind == Kind::Integer ? NC_INT64
                                                         : NC_UBYTE;
      int var = -1;
      check(nc_def_var(ncid, entry.name.c_str(), type, 1, &dim, &var), temporary, "defining " + entry.name);
      const auto length = static_cast<long long>(count);
      check(nc_put_att_longlong(ncid, var, "count", NC_INT64, 1, &length), temporary,
            "defining " + entry.name);
      if (entry.kind == Kind::Bytes) {
        const auto size = static_cast<long long>(entry.elementSize);
        check(nc_put_att_longlong(ncid, var, kElementSize, NC_INT64, 1, &size), temporary,
              "defining " + entry.name);
      }
      ids.push_back(var);
    }
    check(nc_enddef(ncid), temporary, "ending the definitions");
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const auto &entry = entries_[i];
      if (entry.kind == Kind::Real && !entry.reals.empty()) {
        check(nc_put_var_double(ncid, ids[i], entry.reals.data()), temporary, "writing " + entry.name);
      } else if (entry.kind == Kind::Integer && !entry.integers.empty()) {
        static_assert(sizeof(long long) == sizeof(std::int64_t));
        check(nc_put_var_longlong(ncid, ids[i], reinterpret_cast<const long long *>(entry.integers.data())),
              temporary, "writing " + entry.name);
      } else if (entry.kind == Kind::Bytes && !entry.bytes.empty()) {
        check(nc_put_var_uchar(ncid, ids[i], reinterpret_cast<const unsigned char *>(entry.bytes.data())),
              temporary, "writing " + entry.name);
      }
    }
  } catch (...) {
    nc_close(ncid);
    std::filesystem::remove(temporary);
    throw;
  }
  check(nc_close(ncid), temporary, "closing the file");
  syncFile(temporary);
  std::filesystem::rename(temporary, path);
}

RestartReader::RestartReader(std::string path) : path_(std::move(path)) {
  if (nc_open(path_.c_str(), NC_NOWRITE, &ncid_) != NC_NOERR) {
    ncid_ = -1;
    throw InputError(path_ + ": not a blastfdem restart file (netCDF could not open it)");
  }
}

RestartReader::~RestartReader() {
  if (ncid_ >= 0) {
    nc_close(ncid_);
  }
}

void RestartReader::fail(const std::string &name, const std::string &why) const {
  throw InputError(path_ + ": restart entry '" + name + "': " + why +
                   " (a restart file written by another model or version of blastfdem?)");
}

bool RestartReader::has(const std::string &name) const {
  int var = -1;
  return nc_inq_varid(ncid_, name.c_str(), &var) == NC_NOERR;
}

int RestartReader::variable(const std::string &name, int type) const {
  int var = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &var) != NC_NOERR) {
    fail(name, "missing");
  }
  nc_type actual = NC_NAT;
  check(nc_inq_vartype(ncid_, var, &actual), path_, "reading " + name);
  if (actual != type) {
    fail(name, "of another type");
  }
  return var;
}

std::size_t RestartReader::length(int var) const {
  long long count = 0;
  if (nc_get_att_longlong(ncid_, var, "count", &count) != NC_NOERR || count < 0) {
    throw InputError(path_ + ": a restart entry has no element count");
  }
  // The variable holds max(count, 1) values (an empty entry keeps one unused slot): anything else
  // is a damaged file, and reading it into a buffer of `count` would overrun it.
  int rank = 0;
  int dimension = -1;
  std::size_t extent = 0;
  if (nc_inq_varndims(ncid_, var, &rank) != NC_NOERR || rank != 1 ||
      nc_inq_vardimid(ncid_, var, &dimension) != NC_NOERR ||
      nc_inq_dimlen(ncid_, dimension, &extent) != NC_NOERR ||
      extent != std::max<std::size_t>(static_cast<std::size_t>(count), 1)) {
    char name[NC_MAX_NAME + 1] = "?";
    nc_inq_varname(ncid_, var, name);
    fail(name, "its element count does not match its size (a damaged file)");
  }
  return static_cast<std::size_t>(count);
}

std::vector<double> RestartReader::reals(const std::string &name) const {
  const int var = variable(name, NC_DOUBLE);
  std::vector<double> values(std::max<std::size_t>(length(var), 1));
  check(nc_get_var_double(ncid_, var, values.data()), path_, "reading " + name);
  values.resize(length(var));
  return values;
}

double RestartReader::real(const std::string &name) const {
  const auto values = reals(name);
  expectCount(name, 1, values.size());
  return values.front();
}

std::vector<std::int64_t> RestartReader::integers(const std::string &name) const {
  const int var = variable(name, NC_INT64);
  std::vector<std::int64_t> values(std::max<std::size_t>(length(var), 1));
  check(nc_get_var_longlong(ncid_, var, reinterpret_cast<long long *>(values.data())), path_,
        "reading " + name);
  values.resize(length(var));
  return values;
}

std::int64_t RestartReader::integer(const std::string &name) const {
  const auto values = integers(name);
  expectCount(name, 1, values.size());
  return values.front();
}

std::vector<char> RestartReader::bytes(const std::string &name, std::size_t elementSize) const {
  const int var = variable(name, NC_UBYTE);
  long long size = 0;
  if (nc_get_att_longlong(ncid_, var, kElementSize, &size) != NC_NOERR ||
      static_cast<std::size_t>(size) != elementSize) {
    fail(name,
         "its records are " + std::to_string(size) + " bytes, this build's " + std::to_string(elementSize));
  }
  const std::size_t count = length(var);
  if (count % elementSize != 0) {
    fail(name, "its size is not a whole number of records");
  }
  std::vector<char> values(std::max<std::size_t>(count, 1));
  check(nc_get_var_uchar(ncid_, var, reinterpret_cast<unsigned char *>(values.data())), path_,
        "reading " + name);
  values.resize(count);
  return values;
}

std::string RestartReader::text(const std::string &name) const {
  const auto raw = bytes(name, 1);
  return {raw.begin(), raw.end()};
}

void RestartReader::expectCount(const std::string &name, std::size_t count, std::size_t actual) const {
  if (count != actual) {
    fail(name, "holds " + std::to_string(actual) + " values where this model has " + std::to_string(count));
  }
}

} // namespace blast::io
