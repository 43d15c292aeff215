#include "exotendon/output/OutputFiles.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/output/JsonRecords.h"

namespace exotendon {

namespace {
void checkFinite(const nlohmann::json& j, const std::string& where, const std::string& file) {
    if (j.is_number_float() && !std::isfinite(j.get<double>()))
        throw NumericalError("refusing to write " + file + ": " + where + " is " +
                             formatNumber(j.get<double>()) +
                             " (non-finite values are never written)");
    if (j.is_object())
        for (const auto& item : j.items())
            checkFinite(item.value(), where + "/" + item.key(), file);
    if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i)
            checkFinite(j[i], where + "/" + std::to_string(i), file);
}

std::string csvLine(const std::vector<std::string>& cells, const std::string& path) {
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].find_first_of(",\"\n\r") != std::string::npos)
            throw SettingError("cells", "'" + cells[i] + "'",
                               "cannot be written: it holds a comma, quote or line break", path);
        line += (i ? "," : "") + cells[i];
    }
    return line + "\n";
}

// A cell of writeNumberTable: empty for an unknown value where the column may hold one, else the
// number (refused when not finite).
std::string tableCell(double v, bool mayBeUnknown, const std::string& path,
                      const std::string& label, std::size_t row) {
    if (mayBeUnknown && isUnknownCell(v)) return std::string();
    if (!std::isfinite(v))
        throw NumericalError("refusing to write " + path + ": column '" + label + "', row " +
                             std::to_string(row) + " is " + formatNumber(v) +
                             " (non-finite values are never written)");
    return formatNumber(v);
}
}  // namespace

Warnings writeOutputFolder(const std::string& outDir, const AtomicDirectory::Spec& spec,
                           const std::function<void(AtomicDirectory&)>& write) {
    AtomicDirectory dir(outDir, spec);
    // A failure while writing names the temporary folder, which is removed on the way out: say
    // so, and that the target was not touched.
    const std::string untouched = "; nothing was written to " + dir.target().string() +
                                  " (a previous result there is unchanged)";
    try {
        write(dir);
    } catch (const NumericalError& e) {
        throw NumericalError(e.what() + untouched);
    } catch (const InputError& e) {
        throw InputError(e.what() + untouched);
    }
    dir.commit();
    return dir.warnings();
}

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw InputError(path, 0, "", "could not be written");
}

void writeJsonFile(const std::string& path, const nlohmann::json& json) {
    checkFinite(json, "", path);
    writeTextFile(path, json.dump(2) + "\n");
}

nlohmann::json warningsJson(const std::vector<std::string>& warnings) {
    nlohmann::json j = nlohmann::json::array();
    for (const std::string& w : warnings) j.push_back(plainParameterNames(w));
    return j;
}

std::string numberCell(double value, const std::string& path, const std::string& column) {
    if (!std::isfinite(value))
        throw NumericalError("refusing to write " + path + ": column '" + column + "' is " +
                             formatNumber(value) + " (non-finite values are never written)");
    return formatNumber(value);
}

void writeCellTable(const std::string& path, const std::vector<std::string>& labels,
                    const std::vector<std::vector<std::string>>& rows) {
    std::string text = csvLine(labels, path);
    for (const auto& row : rows) {
        if (row.size() != labels.size())
            throw SettingError(
                "rows", std::to_string(row.size()) + " cells",
                "a row must have one cell per label (" + std::to_string(labels.size()) + ")", path);
        text += csvLine(row, path);
    }
    writeTextFile(path, text);
}

void writeNumberTable(const std::string& path, const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& unknownable) {
    std::vector<bool> mayBeUnknown;
    for (const std::string& label : labels)
        mayBeUnknown.push_back(std::find(unknownable.begin(), unknownable.end(), label) !=
                               unknownable.end());
    std::vector<std::vector<std::string>> cells;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != labels.size())
            throw SettingError("rows", std::to_string(rows[i].size()) + " values",
                               "row " + std::to_string(i + 1) + " must have one value per label (" +
                                   std::to_string(labels.size()) + ")",
                               path);
        std::vector<std::string> row;
        for (std::size_t j = 0; j < labels.size(); ++j) {
            row.push_back(tableCell(rows[i][j], mayBeUnknown[j], path, labels[j], i + 1));
        }
        cells.push_back(std::move(row));
    }
    writeCellTable(path, labels, cells);
}

void writeSeriesFiles(AtomicDirectory& dir, const std::string& stem, const std::string& storageName,
                      const StrideSeries& series,
                      const std::vector<std::pair<std::string, std::string>>& header) {
    writeSeriesFiles(dir, stem, storageName, series, header, {});
}

void writeSeriesFiles(AtomicDirectory& dir, const std::string& stem, const std::string& storageName,
                      const StrideSeries& series,
                      const std::vector<std::pair<std::string, std::string>>& header,
                      const std::vector<SeriesColumn>& extra) {
    std::vector<std::string> labels;
    std::vector<const std::vector<double>*> values;
    for (const SeriesColumn& c : seriesColumns(series))
        labels.push_back(c.label), values.push_back(c.values);
    for (const SeriesColumn& c : extra) labels.push_back(c.label), values.push_back(c.values);
    writeStorage(dir.file(stem + ".sto"), storageName, labels, values, false, header);
    writeCsv(dir.file(stem + ".csv"), labels, values);
}

}  // namespace exotendon
