#pragma once
/// @file
/// Plain CSV tables: optional `#` comment lines, one label line, then numeric rows, all
/// comma-separated. The first column is time [s] whatever its label; it must increase
/// strictly. Labels may be wrapped in double quotes (removed); cells may not hold commas.
/// Units are whatever the file says in its labels (e.g. `_deg`): this reader converts nothing.

#include <string>
#include <vector>

#include "exotendon/io/Table.h"

namespace exotendon {

/// Reads a CSV file. Lines starting with `#` before the label line go to Table::comments;
/// Table::name is the file stem; Table::inDegrees stays nullopt. Throws InputError (file,
/// 1-based line, column, what was expected) for the same faults as readStorage: missing or
/// empty file, no label line, empty or duplicate label, a row with the wrong count of values, a
/// non-numeric, NaN or infinite cell, non-increasing time, fewer than 2 data rows.
Table readCsv(const std::string& path);

/// Parses the text of a CSV file as readCsv does (readCsv reads the file and calls this);
/// `source` names it in messages, becomes Table::source and gives Table::name (its stem).
Table parseCsvText(const std::string& text, const std::string& source);

/// Writes `comments` as `# ...` lines, the labels and the rows, comma-separated; labels[0] /
/// columns[0] are time [s]. Numbers are written with the shortest text that reads back
/// bitwise. Throws NumericalError (column, row) for a non-finite value before anything is
/// written, InputError if the file cannot be written, std::invalid_argument for inconsistent
/// arguments (counts, lengths, labels with commas, quotes or newlines, comments with newlines).
void writeCsv(const std::string& path, const std::vector<std::string>& labels,
              const std::vector<const std::vector<double>*>& columns,
              const std::vector<std::string>& comments = {});

}  // namespace exotendon
