#pragma once
/// @file
/// @internal (not installed: the output writers' own helpers, on io/AtomicDirectory.h)
/// The small writers every output folder is composed of (§10): text, JSON, numeric tables and
/// the per-condition series files. One rule for every file: numbers are written by formatNumber
/// (core/Format.h; shortest text that reads back exactly) and a non-finite number is never
/// written — the writers throw NumericalError naming the file and the place instead. A value the
/// run does not know (kUnknownCell, io/CsvFile.h: the cost per distance without a walking speed)
/// is an empty cell, only in the columns a writer declares may hold one (writeNumberTable).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/io/AtomicDirectory.h"

namespace exotendon {

/// Writes the output folder `outDir` as `spec` says, whole or not at all: `write` fills the
/// temporary folder, then it replaces the target. A failure while writing says that nothing was
/// written to the target (a previous result there is unchanged). Returns the folder's warnings.
Warnings writeOutputFolder(const std::string& outDir, const AtomicDirectory::Spec& spec,
                           const std::function<void(AtomicDirectory&)>& write);

/// Writes `text` to `path`; throws InputError naming it if that fails.
void writeTextFile(const std::string& path, const std::string& text);

/// A cell of a written table: `value` by formatNumber; throws NumericalError naming `column` of
/// `path` for a non-finite value.
std::string numberCell(double value, const std::string& path, const std::string& column);

/// One row of cells per line, cells and labels separated by commas (no quoting: the caller's
/// text cells hold no comma, quote or newline — checked, std::invalid_argument).
void writeCellTable(const std::string& path, const std::vector<std::string>& labels,
                    const std::vector<std::vector<std::string>>& rows);

/// A table of numbers, one row per condition (not a time series), as CSV with formatNumber
/// cells; throws NumericalError naming column and row for a non-finite value. In the columns
/// labelled as one of `unknownable` (and only there) kUnknownCell (io/CsvFile.h) is written as an
/// empty cell: a value the run does not know (readCsv(path, unknownable) reads it back).
void writeNumberTable(const std::string& path, const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& unknownable = {});

/// Writes every time series of `series` (seriesColumns) as `<stem>.sto` (OpenSim Storage named
/// `storageName`, with the `header` key=value lines) and `<stem>.csv` in `dir`, stem relative to
/// the folder (e.g. "series/stride1_k03_0.500").
void writeSeriesFiles(AtomicDirectory& dir, const std::string& stem, const std::string& storageName,
                      const StrideSeries& series,
                      const std::vector<std::pair<std::string, std::string>>& header);
/// The same with the columns `extra` (one value per sample each) after those of `series`.
void writeSeriesFiles(AtomicDirectory& dir, const std::string& stem, const std::string& storageName,
                      const StrideSeries& series,
                      const std::vector<std::pair<std::string, std::string>>& header,
                      const std::vector<SeriesColumn>& extra);

}  // namespace exotendon
