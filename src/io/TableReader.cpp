#include "TableReader.h"

#include "YamlReader.h"
#include "blast/core/Error.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <vector>

namespace blast::io {
namespace {
// A table of 10^6 entries of ten values is ~100 MB; past this it is not read.
constexpr std::uintmax_t kMaxTableBytes = 256U << 20U;

std::string trimmed(const std::string &text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool skipped(const std::string &line) {
  const std::string text = trimmed(line);
  return text.empty() || text.front() == '#';
}

// Splits one line into trimmed cells; false when a quote is left open.
bool splitCells(const std::string &line, std::vector<std::string> &cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  bool wasQuoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && trimmed(cell).empty()) {
      quoted = true;
      wasQuoted = true;
      cell.clear();
    } else if (c == ',') {
      cells.push_back(wasQuoted ? cell : trimmed(cell));
      cell.clear();
      wasQuoted = false;
    } else if (!wasQuoted || (c != ' ' && c != '\t' && c != '\r')) {
      cell += c;
    }
  }
  cells.push_back(wasQuoted ? cell : trimmed(cell));
  return !quoted;
}

bool plainName(const std::string &name) {
  if (name.empty()) {
    return false;
  }
  for (const char c : name) {
    const bool allowed =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!allowed) {
      return false;
    }
  }
  return true;
}
} // namespace

InputValue readTableRows(const std::string &path, const std::string &where) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxTableBytes) {
    throw InputError(path, 0, where,
                     "the table has " + std::to_string(bytes) + " bytes; at most " +
                         std::to_string(kMaxTableBytes) + " are read");
  }
  std::ifstream in(path, std::ios::binary);
  if (error || !in) {
    throw InputError(path, 0, where, "cannot open the table file");
  }
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  InputValue rows;
  rows.kind = InputValue::Kind::Sequence;
  rows.line = 1;
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) {
    text.erase(0, 3); // the byte-order mark a spreadsheet's "CSV UTF-8" starts with
  }
  long values = 0; // against the bound a YAML file has
  std::vector<std::string> header;
  std::vector<std::string> cells;
  std::string line;
  int lineNumber = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    line.assign(text, start, end - start);
    start = end + 1;
    ++lineNumber;
    if (skipped(line)) {
      continue;
    }
    if (!splitCells(line, cells)) {
      throw InputError(path, lineNumber, where, "a double quote is not closed on its line");
    }
    if (header.empty()) {
      std::unordered_map<std::string, std::size_t> seen;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (!plainName(cells[k])) {
          throw InputError(path, lineNumber, where,
                           "column " + std::to_string(k + 1) + " of the header: '" + cells[k] +
                               "' is not a key name (letters, digits, _)");
        }
        if (!seen.emplace(cells[k], k).second) {
          throw InputError(path, lineNumber, where, "the header names '" + cells[k] + "' twice");
        }
      }
      header = cells;
      continue;
    }
    if (cells.size() != header.size()) {
      throw InputError(path, lineNumber, where,
                       "the line has " + std::to_string(cells.size()) + " values; the header names " +
                           std::to_string(header.size()) + " keys");
    }
    values += 1 + static_cast<long>(header.size());
    if (values > kMaxInputNodes) {
      throw InputError(path, lineNumber, where,
                       "the table holds more than " + std::to_string(kMaxInputNodes) +
                           " values; a model is far smaller");
    }
    InputValue row;
    row.kind = InputValue::Kind::Map;
    row.line = lineNumber;
    row.entries.reserve(header.size());
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (cells[k].empty()) {
        continue;
      }
      InputEntry entry;
      entry.key = header[k];
      entry.line = lineNumber;
      entry.value.kind = InputValue::Kind::Scalar;
      entry.value.line = lineNumber;
      entry.value.scalar = std::move(cells[k]);
      row.entries.push_back(std::move(entry));
    }
    rows.items.push_back(std::move(row));
  }
  if (header.empty()) {
    throw InputError(path, 0, where, "the table has no header line naming its keys");
  }
  return rows;
}

} // namespace blast::io
