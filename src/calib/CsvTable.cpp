#include "blast/calib/CsvTable.h"

#include "blast/core/Error.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace blast::calib {
namespace {
std::string trim(const std::string &text) {
  const auto first = text.find_first_not_of(" \t\r\"");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = text.find_last_not_of(" \t\r\"");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> splitFields(const std::string &line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    fields.push_back(trim(field));
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}
} // namespace

CsvTable CsvTable::load(const std::string &path) {
  std::ifstream in(path);
  if (!in) {
    throw Error(path + ": cannot open the CSV file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return fromString(text.str(), path);
}

CsvTable CsvTable::fromString(const std::string &text, const std::string &sourceName) {
  CsvTable table;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first header.
  const std::string bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::string line;
  int lineNumber = 0;
  bool haveHeader = false;
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') {
      continue;
    }
    const auto fields = splitFields(line);
    if (!haveHeader) {
      haveHeader = true;
      for (const auto &header : fields) {
        table.headers_.push_back(header);
        const auto open = header.find('[');
        const auto close = header.rfind(']');
        if (open != std::string::npos && close != std::string::npos && close > open) {
          table.names_.push_back(trim(header.substr(0, open)));
          table.units_.push_back(trim(header.substr(open + 1, close - open - 1)));
        } else {
          table.names_.push_back(header);
          table.units_.emplace_back();
        }
      }
      table.columns_.resize(fields.size());
      continue;
    }
    if (fields.size() != table.headers_.size()) {
      throw Error(sourceName + ":" + std::to_string(lineNumber) + ": expected " +
                  std::to_string(table.headers_.size()) + " comma-separated values, found " +
                  std::to_string(fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(fields[i], &used);
      } catch (const std::exception &) {
        used = 0;
      }
      if (used == 0 || used != fields[i].size() || !std::isfinite(value)) {
        throw Error(sourceName + ":" + std::to_string(lineNumber) + ": '" + fields[i] + "' in column '" +
                    table.headers_[i] + "' is not a finite number");
      }
      table.columns_[i].push_back(value);
    }
  }
  if (!haveHeader) {
    throw Error(sourceName + ": the CSV file has no header line");
  }
  return table;
}

int CsvTable::find(const std::string &column) const {
  const std::string wanted = trim(column);
  for (std::size_t i = 0; i < headers_.size(); ++i) {
    if (headers_[i] == wanted || names_[i] == wanted) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

} // namespace blast::calib
