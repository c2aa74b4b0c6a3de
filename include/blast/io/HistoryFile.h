#pragma once
// Time series in netCDF (classic 64-bit offset format, so that a killed run leaves a
// readable file: each record is synced as it is written). Every variable has a `units`
// attribute; non-finite values are refused, never written.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace blast::io {

class HistoryWriter {
public:
  explicit HistoryWriter(const std::string &path);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter &) = delete;
  HistoryWriter &operator=(const HistoryWriter &) = delete;

  // Definition phase.
  void addDimension(const std::string &name, std::size_t length);
  // A char variable "<dimension>_name" holding one label per entry of the dimension.
  void addLabels(const std::string &dimension, const std::vector<std::string> &labels);
  // A time series: (time) when dimension is empty, else (time, dimension). Returns its id.
  int addSeries(const std::string &name, const std::string &units, const std::string &longName,
                const std::string &dimension = "");
  void addGlobalAttribute(const std::string &name, const std::string &value);
  void endDefinition();

  // Data phase: start a record at time t, then write each series for it.
  void beginRecord(double time);
  void write(int series, double value);
  void write(int series, std::span<const double> values);
  // Makes the records so far durable on disk.
  void flush();
  // A restarted run's first records: records 0..count-1 of every series of this file (time
  // included) copied from `source`, a history of the same model (the run it continues), which must
  // hold them under the same names and shapes. After endDefinition, before any record.
  void copyRecords(const std::string &source, std::size_t count);
  [[nodiscard]] std::size_t records() const { return records_; }

private:
  struct Series {
    std::string name;
    int varId = -1;
    std::size_t length = 1; // 1 for scalars
  };
  void check(int status, const std::string &what) const;
  int dimensionId(const std::string &name) const;

  std::string path_;
  int ncid_ = -1;
  int timeDim_ = -1;
  int timeVar_ = -1;
  bool defining_ = true;
  std::size_t records_ = 0;
  std::vector<Series> series_;
  std::vector<std::pair<std::string, std::vector<std::string>>> pendingLabels_;
};

// Reads what HistoryWriter wrote (or any netCDF file with a time series).
class HistoryReader {
public:
  explicit HistoryReader(const std::string &path);
  ~HistoryReader();
  HistoryReader(const HistoryReader &) = delete;
  HistoryReader &operator=(const HistoryReader &) = delete;

  [[nodiscard]] bool hasVariable(const std::string &name) const;
  [[nodiscard]] std::vector<double> time() const { return series("time"); }
  // The whole series of a (time) variable, or column `index` of a (time, n) variable.
  [[nodiscard]] std::vector<double> series(const std::string &name, std::size_t index = 0) const;
  [[nodiscard]] std::string units(const std::string &name) const;
  [[nodiscard]] std::vector<std::string> labels(const std::string &dimension) const;
  [[nodiscard]] std::vector<std::string> variables() const;
  [[nodiscard]] std::size_t dimensionLength(const std::string &name) const;

private:
  void check(int status, const std::string &what) const;
  std::string path_;
  int ncid_ = -1;
};

} // namespace blast::io
