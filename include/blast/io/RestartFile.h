#pragma once
// Restart files: a run's whole state at a record, to continue it later exactly (bit for bit, with
// the same build and thread count). A named set of arrays in one netCDF file (classic 64-bit
// data, CDF5): doubles as NC_DOUBLE, integers as NC_INT64, plain structs as their bytes (NC_UBYTE, with
// the element size as an attribute, checked when read back). `ncdump -h` lists what it holds.
//
// RestartWriter collects the entries in memory and commit() writes them to PATH.tmp, syncs it and
// renames it over PATH: a run killed while writing leaves the previous restart file whole.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace blast::io {

class RestartWriter {
public:
  void put(const std::string &name, std::span<const double> values);
  void put(const std::string &name, double value) { put(name, std::span<const double>(&value, 1)); }
  void putIntegers(const std::string &name, std::span<const std::int64_t> values);
  void putInteger(const std::string &name, std::int64_t value) {
    putIntegers(name, std::span<const std::int64_t>(&value, 1));
  }
  void putText(const std::string &name, const std::string &text);
  template <class T> void putRecords(const std::string &name, const std::vector<T> &values) {
    static_assert(std::is_trivially_copyable_v<T>, "a restart record must be a plain struct");
    std::vector<char> bytes(values.size() * sizeof(T));
    if (!bytes.empty()) {
      std::memcpy(bytes.data(), values.data(), bytes.size());
    }
    putBytes(name, std::move(bytes), sizeof(T));
  }
  // A list of lists, as the concatenation and the offsets where each list starts (+ the end).
  template <class T> void putNested(const std::string &name, const std::vector<std::vector<T>> &lists) {
    std::vector<T> flat;
    std::vector<std::int64_t> starts{0};
    for (const auto &list : lists) {
      flat.insert(flat.end(), list.begin(), list.end());
      starts.push_back(static_cast<std::int64_t>(flat.size()));
    }
    putRecords(name, flat);
    putIntegers(name + ".starts", starts);
  }

  // Writes the file atomically (above). Throws blast::Error naming the file on failure.
  void commit(const std::string &path) const;

private:
  enum class Kind { Real, Integer, Bytes };
  struct Entry {
    std::string name;
    Kind kind = Kind::Real;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
    std::vector<char> bytes;
    std::size_t elementSize = 1;
  };
  void putBytes(const std::string &name, std::vector<char> bytes, std::size_t elementSize);
  Entry &add(const std::string &name, Kind kind);
  std::vector<Entry> entries_;
};

// Reads what RestartWriter wrote. A missing entry, or one of another type or element size, throws
// blast::InputError naming the file and the entry (a restart file of another model or version).
class RestartReader {
public:
  explicit RestartReader(std::string path);
  ~RestartReader();
  RestartReader(const RestartReader &) = delete;
  RestartReader &operator=(const RestartReader &) = delete;

  [[nodiscard]] const std::string &path() const { return path_; }
  [[nodiscard]] bool has(const std::string &name) const;
  [[nodiscard]] std::vector<double> reals(const std::string &name) const;
  [[nodiscard]] double real(const std::string &name) const;
  [[nodiscard]] std::vector<std::int64_t> integers(const std::string &name) const;
  [[nodiscard]] std::int64_t integer(const std::string &name) const;
  [[nodiscard]] std::string text(const std::string &name) const;
  template <class T> [[nodiscard]] std::vector<T> records(const std::string &name) const {
    static_assert(std::is_trivially_copyable_v<T>, "a restart record must be a plain struct");
    const std::vector<char> raw = bytes(name, sizeof(T));
    std::vector<T> values(raw.size() / sizeof(T));
    if (!raw.empty()) {
      std::memcpy(values.data(), raw.data(), raw.size());
    }
    return values;
  }
  template <class T> [[nodiscard]] std::vector<std::vector<T>> nested(const std::string &name) const {
    const std::vector<T> flat = records<T>(name);
    const std::vector<std::int64_t> starts = integers(name + ".starts");
    std::vector<std::vector<T>> lists;
    for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
      if (starts[i] < 0 || starts[i] > starts[i + 1] ||
          static_cast<std::size_t>(starts[i + 1]) > flat.size()) {
        fail(name, "its list offsets do not fit its data");
      }
      lists.emplace_back(flat.begin() + starts[i], flat.begin() + starts[i + 1]);
    }
    return lists;
  }
  // Fails unless entry `name` holds exactly `count` elements (a state of the model's own size).
  void expectCount(const std::string &name, std::size_t count, std::size_t actual) const;
  [[noreturn]] void fail(const std::string &name, const std::string &why) const;

private:
  [[nodiscard]] std::vector<char> bytes(const std::string &name, std::size_t elementSize) const;
  [[nodiscard]] int variable(const std::string &name, int type) const;
  [[nodiscard]] std::size_t length(int var) const;
  std::string path_;
  int ncid_ = -1;
};

} // namespace blast::io
