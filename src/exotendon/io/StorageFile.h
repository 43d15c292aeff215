#pragma once
/// @file
/// OpenSim Storage files (.sto, .mot), version 1 (OpenSim 3, e.g. IK/ID output) and the later
/// header styles (OpenSim 4 `version=3` with path labels, old `datacolumns N` headers):
///
///     <name>                  first line, unless it holds '='
///     key=value ...           e.g. version=1, nRows=151, nColumns=11, inDegrees=yes
///     free text ...
///     endheader
///     time<TAB>label<TAB>...  one label line
///     0.0<TAB>1.5<TAB>...     numeric rows
///
/// Cells are split on tabs when a line has tabs, else on whitespace. `nRows` and `nColumns`
/// are hints: when they disagree with the data, the data win and a warning is added.

#include <string>
#include <utility>
#include <vector>

#include "exotendon/io/Table.h"

namespace exotendon {

/// Reads a .sto/.mot file. Throws InputError (file, 1-based line, column, what was expected)
/// for: a missing or unreadable file, an empty file, no `endheader`, no label line, an empty or
/// duplicate label, a row with the wrong count of values, a non-numeric, NaN or infinite cell,
/// time that does not increase strictly, fewer than 2 data rows.
///
/// Example:
/// @code
/// const Table ik = readStorage("subject01_walk_IK.mot");
/// const std::vector<double>& t = ik.time();                   // [s]
/// const std::vector<double>& q = ik.column("ankle_angle_r");  // file units: see inDegrees
/// const bool degrees = ik.inDegrees.value_or(false);          // what the header claims
/// @endcode
Table readStorage(const std::string& path);

/// Parses the text of a .sto/.mot file as readStorage does (readStorage reads the file and calls
/// this); `source` names it in messages and becomes Table::source.
Table parseStorageText(const std::string& text, const std::string& source);

/// Writes an OpenSim-readable Storage file (version=1): `name`, `version=1`, `nRows`,
/// `nColumns` (time included), `inDegrees=yes|no`, the `extraHeader` key=value lines,
/// `endheader`, the tab-separated labels and the rows. labels[0]/columns[0] are time [s].
/// Numbers are written with the shortest text that reads back bitwise. Throws NumericalError
/// (column, row) for a non-finite value before anything is written, InputError if the file
/// cannot be written, std::invalid_argument for inconsistent arguments (label and column
/// counts, column lengths, tabs or newlines in labels, a reserved or malformed header key).
void writeStorage(const std::string& path, const std::string& name,
                  const std::vector<std::string>& labels,
                  const std::vector<const std::vector<double>*>& columns, bool inDegrees = false,
                  const std::vector<std::pair<std::string, std::string>>& extraHeader = {});

}  // namespace exotendon
