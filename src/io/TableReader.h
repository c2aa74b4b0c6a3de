#pragma once
// A list of mappings written as a table (CSV) instead of YAML, for networks of thousands of
// entries: `chambers: {table: chambers.csv}`. The first line that is not blank or a comment ('#')
// names the keys; each further line is one entry, its cells the values of those keys. An empty
// cell leaves its key out (its default applies). Cells are trimmed; a cell in double quotes may
// hold commas ("" is a quote). Errors throw an InputError naming the table file and line.
#include "InputValue.h"

#include <string>

namespace blast::io {

// The table's entries as a sequence of mappings; `where` names the key that refers to it in
// messages ("chambers.table").
[[nodiscard]] InputValue readTableRows(const std::string &path, const std::string &where);

} // namespace blast::io
