#include "blast/io/HistoryFile.h"

#include "blast/core/Error.h"

#include <netcdf.h>

#include <algorithm>
#include <cmath>

namespace blast::io {

void HistoryWriter::check(int status, const std::string &what) const {
  if (status != NC_NOERR) {
    throw Error(path_ + ": netCDF error while " + what + ": " + nc_strerror(status));
  }
}

HistoryWriter::HistoryWriter(const std::string &path) : path_(path) {
  check(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &ncid_), "creating the file");
  check(nc_def_dim(ncid_, "time", NC_UNLIMITED, &timeDim_), "defining time");
  check(nc_def_var(ncid_, "time", NC_DOUBLE, 1, &timeDim_, &timeVar_), "defining time");
  const std::string units = "s";
  check(nc_put_att_text(ncid_, timeVar_, "units", units.size(), units.c_str()), "writing units");
  const std::string name = "simulated time";
  check(nc_put_att_text(ncid_, timeVar_, "long_name", name.size(), name.c_str()), "writing long_name");
}

HistoryWriter::~HistoryWriter() {
  if (ncid_ >= 0) {
    if (defining_) {
      nc_enddef(ncid_);
    }
    nc_close(ncid_);
  }
}

int HistoryWriter::dimensionId(const std::string &name) const {
  int id = -1;
  check(nc_inq_dimid(ncid_, name.c_str(), &id), "looking up dimension '" + name + "'");
  return id;
}

void HistoryWriter::addDimension(const std::string &name, std::size_t length) {
  int id = -1;
  check(nc_def_dim(ncid_, name.c_str(), std::max<std::size_t>(length, 1), &id), "defining dimension " + name);
}

void HistoryWriter::addLabels(const std::string &dimension, const std::vector<std::string> &labels) {
  std::size_t width = 1;
  for (const auto &label : labels) {
    width = std::max(width, label.size() + 1);
  }
  const std::string lengthDim = dimension + "_name_length";
  addDimension(lengthDim, width);
  const int dims[2] = {dimensionId(dimension), dimensionId(lengthDim)};
  int var = -1;
  check(nc_def_var(ncid_, (dimension + "_name").c_str(), NC_CHAR, 2, dims, &var), "defining labels");
  pendingLabels_.emplace_back(dimension + "_name", labels);
}

int HistoryWriter::addSeries(const std::string &name, const std::string &units, const std::string &longName,
                             const std::string &dimension) {
  Series entry;
  entry.name = name;
  int dims[2] = {timeDim_, -1};
  int rank = 1;
  if (!dimension.empty()) {
    dims[1] = dimensionId(dimension);
    check(nc_inq_dimlen(ncid_, dims[1], &entry.length), "reading dimension " + dimension);
    rank = 2;
  }
  check(nc_def_var(ncid_, name.c_str(), NC_DOUBLE, rank, dims, &entry.varId), "defining variable " + name);
  check(nc_put_att_text(ncid_, entry.varId, "units", units.size(), units.c_str()),
        "writing units of " + name);
  check(nc_put_att_text(ncid_, entry.varId, "long_name", longName.size(), longName.c_str()),
        "writing long_name of " + name);
  series_.push_back(entry);
  return static_cast<int>(series_.size() - 1);
}

void HistoryWriter::addGlobalAttribute(const std::string &name, const std::string &value) {
  check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()),
        "writing attribute " + name);
}

void HistoryWriter::endDefinition() {
  check(nc_enddef(ncid_), "ending definitions");
  defining_ = false;
  for (const auto &[varName, labels] : pendingLabels_) {
    int var = -1;
    check(nc_inq_varid(ncid_, varName.c_str(), &var), "looking up " + varName);
    int dims[2];
    check(nc_inq_vardimid(ncid_, var, dims), "reading dims of " + varName);
    std::size_t width = 0;
    check(nc_inq_dimlen(ncid_, dims[1], &width), "reading label width");
    for (std::size_t i = 0; i < labels.size(); ++i) {
      std::string padded = labels[i];
      padded.resize(width, '\0');
      const std::size_t start[2] = {i, 0};
      const std::size_t count[2] = {1, width};
      check(nc_put_vara_text(ncid_, var, start, count, padded.data()), "writing labels");
    }
  }
  pendingLabels_.clear();
  flush();
}

void HistoryWriter::beginRecord(double time) {
  if (defining_) {
    endDefinition();
  }
  if (!std::isfinite(time)) {
    throw SolverError(path_ + ": refusing to write a non-finite time");
  }
  const std::size_t index = records_;
  check(nc_put_var1_double(ncid_, timeVar_, &index, &time), "writing time");
  ++records_;
}

void HistoryWriter::write(int series, double value) {
  write(series, std::span<const double>(&value, 1));
}

void HistoryWriter::write(int series, std::span<const double> values) {
  const Series &entry = series_.at(static_cast<std::size_t>(series));
  if (records_ == 0) {
    throw Error(path_ + ": write of '" + entry.name + "' before beginRecord");
  }
  if (values.size() != entry.length) {
    throw Error(path_ + ": variable '" + entry.name + "' takes " + std::to_string(entry.length) +
                " values, got " + std::to_string(values.size()));
  }
  for (const double v : values) {
    if (!std::isfinite(v)) {
      throw SolverError(path_ + ": non-finite value of '" + entry.name + "' at record " +
                        std::to_string(records_ - 1) + "; refusing to write it");
    }
  }
  const std::size_t start[2] = {records_ - 1, 0};
  const std::size_t count[2] = {1, entry.length};
  check(nc_put_vara_double(ncid_, entry.varId, start, count, values.data()), "writing " + entry.name);
}

void HistoryWriter::copyRecords(const std::string &source, std::size_t count) {
  if (defining_) {
    endDefinition();
  }
  if (records_ != 0) {
    throw Error(path_ + ": records copied into a history that has records");
  }
  const HistoryReader reader(source);
  if (reader.dimensionLength("time") < count) {
    throw InputError(source + ": holds " + std::to_string(reader.dimensionLength("time")) +
                     " records, the restart file was written after " + std::to_string(count));
  }
  const auto copy = [&](const std::string &name, int var, std::size_t length) {
    if (!reader.hasVariable(name)) {
      throw InputError(source + ": has no series '" + name + "' (the history of another model?)");
    }
    std::vector<double> values(count * length);
    for (std::size_t j = 0; j < length; ++j) {
      const std::vector<double> column = reader.series(name, j);
      for (std::size_t i = 0; i < count; ++i) {
        values[i * length + j] = column[i];
      }
    }
    if (count > 0) {
      const std::size_t start[2] = {0, 0};
      const std::size_t extent[2] = {count, length};
      check(nc_put_vara_double(ncid_, var, start, extent, values.data()), "copying " + name);
    }
  };
  copy("time", timeVar_, 1);
  for (const auto &entry : series_) {
    copy(entry.name, entry.varId, entry.length);
  }
  records_ = count;
  flush();
}

void HistoryWriter::flush() {
  check(nc_sync(ncid_), "syncing");
}

void HistoryReader::check(int status, const std::string &what) const {
  if (status != NC_NOERR) {
    throw Error(path_ + ": netCDF error while " + what + ": " + nc_strerror(status));
  }
}

HistoryReader::HistoryReader(const std::string &path) : path_(path) {
  check(nc_open(path.c_str(), NC_NOWRITE, &ncid_), "opening");
}

HistoryReader::~HistoryReader() {
  if (ncid_ >= 0) {
    nc_close(ncid_);
  }
}

bool HistoryReader::hasVariable(const std::string &name) const {
  int var = -1;
  return nc_inq_varid(ncid_, name.c_str(), &var) == NC_NOERR;
}

std::vector<std::string> HistoryReader::variables() const {
  int count = 0;
  check(nc_inq_nvars(ncid_, &count), "counting variables");
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) {
    char name[NC_MAX_NAME + 1];
    check(nc_inq_varname(ncid_, i, name), "reading variable names");
    out.emplace_back(name);
  }
  return out;
}

std::size_t HistoryReader::dimensionLength(const std::string &name) const {
  int dim = -1;
  check(nc_inq_dimid(ncid_, name.c_str(), &dim), "looking up dimension " + name);
  std::size_t length = 0;
  check(nc_inq_dimlen(ncid_, dim, &length), "reading dimension " + name);
  return length;
}

std::vector<double> HistoryReader::series(const std::string &name, std::size_t index) const {
  int var = -1;
  check(nc_inq_varid(ncid_, name.c_str(), &var), "looking up variable '" + name + "'");
  int rank = 0;
  check(nc_inq_varndims(ncid_, var, &rank), "reading rank of " + name);
  int dims[NC_MAX_VAR_DIMS];
  check(nc_inq_vardimid(ncid_, var, dims), "reading dims of " + name);
  std::size_t records = 0;
  check(nc_inq_dimlen(ncid_, dims[0], &records), "reading records");
  std::vector<double> out(records);
  if (records == 0) {
    return out;
  }
  if (rank == 1) {
    check(nc_get_var_double(ncid_, var, out.data()), "reading " + name);
    return out;
  }
  std::size_t columns = 0;
  check(nc_inq_dimlen(ncid_, dims[1], &columns), "reading columns");
  if (index >= columns) {
    throw Error(path_ + ": variable '" + name + "' has " + std::to_string(columns) + " columns, asked for " +
                std::to_string(index));
  }
  const std::size_t start[2] = {0, index};
  const std::size_t count[2] = {records, 1};
  check(nc_get_vara_double(ncid_, var, start, count, out.data()), "reading " + name);
  return out;
}

std::string HistoryReader::units(const std::string &name) const {
  int var = -1;
  check(nc_inq_varid(ncid_, name.c_str(), &var), "looking up variable '" + name + "'");
  std::size_t length = 0;
  if (nc_inq_attlen(ncid_, var, "units", &length) != NC_NOERR) {
    return "";
  }
  std::string text(length, '\0');
  check(nc_get_att_text(ncid_, var, "units", text.data()), "reading units of " + name);
  return text;
}

std::vector<std::string> HistoryReader::labels(const std::string &dimension) const {
  int var = -1;
  check(nc_inq_varid(ncid_, (dimension + "_name").c_str(), &var), "looking up labels of " + dimension);
  int dims[2];
  check(nc_inq_vardimid(ncid_, var, dims), "reading label dims");
  std::size_t count = 0;
  std::size_t width = 0;
  check(nc_inq_dimlen(ncid_, dims[0], &count), "reading label count");
  check(nc_inq_dimlen(ncid_, dims[1], &width), "reading label width");
  std::vector<char> raw(count * width);
  check(nc_get_var_text(ncid_, var, raw.data()), "reading labels");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    std::string label(raw.data() + i * width, width);
    label.resize(std::min(label.find('\0'), label.size()));
    out.push_back(label);
  }
  return out;
}

} // namespace blast::io
