#pragma once
/// @file
/// The rows of summary.csv and strides.csv, the same for every command that summarises a
/// stiffness grid (sweep, forward): every StrideSummary field (strideSummaryFields, its order),
/// and in summary.csv after the means `n_strides`, then `<field>_sd` (over strides) and
/// `<field>_rel` (mean relative to K_EXO = 0, energetics/SweepStatistics.h normalizeTo) of the
/// key fields; and the sweet-spot record of summary.json.

#include <string>
#include <vector>

#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/energetics/SweepStatistics.h"

namespace exotendon {

/// The fields that also get `_sd` and `_rel` columns in summary.csv (labels of
/// strideSummaryFields), in column order.
const std::vector<std::string>& summaryKeyFields();

/// The member of StrideSummary labelled `label` (strideSummaryFields); throws std::logic_error
/// for an unknown label.
const SummaryField& summaryField(const std::string& label);

/// (`triceps`: with §13.2's block, strideSummaryFields(true), as a `--triceps split` run writes)
/// summary.csv's labels: every field, n_strides, the key fields' _sd, then their _rel.
std::vector<std::string> summaryTableLabels(bool triceps = false);

/// true for the fields known only with the walking speed: the cost per distance
/// (met_cost_J_per_kg_m, StrideSummary::costOfTransport, which is 0 without a speed). Without
/// one every output says unknown: an empty cell, null in JSON (issue 31).
bool needsSpeed(const SummaryField& f);

/// The value of field `f` of `summary` as every output gives it: kUnknownCell (io/CsvFile.h;
/// an empty cell, null in JSON) where the run lacks what the field needs (needsSpeed without a
/// walking speed: `speedKnown` false), else f(summary).
double summaryValue(const SummaryField& f, const StrideSummary& summary, bool speedKnown);

/// The columns of summary.csv and strides.csv (and designs.csv) that may be unknown: each field
/// that needs the walking speed, with its _sd and _rel columns where it has them (the
/// `unknownable` columns of writeNumberTable and readCsv).
std::vector<std::string> unknownableSummaryColumns();

/// summary.csv's row of one stiffness, in summaryTableLabels order (summaryValue: unknown
/// fields are kUnknownCell).
std::vector<double> summaryTableRow(const SummaryStatistics& statistics,
                                    const StrideSummary& normalized, bool speedKnown,
                                    bool triceps = false);

/// The labels of every StrideSummary field, in output order (strides.csv after its first
/// columns).
std::vector<std::string> strideSummaryLabels(bool triceps = false);

/// Every field of `summary` in strideSummaryLabels order (summaryValue).
std::vector<double> strideSummaryValues(const StrideSummary& summary, bool speedKnown,
                                        bool triceps = false);

}  // namespace exotendon
