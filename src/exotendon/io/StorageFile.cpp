#include "exotendon/io/StorageFile.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Text.h"

namespace exotendon {

namespace {

/// Tab-separated when the line has a tab, else whitespace-separated; cells trimmed.
std::vector<std::string> splitStorageRow(const std::string& line) {
    std::vector<std::string> cells;
    if (line.find('\t') != std::string::npos) {
        std::size_t begin = 0;
        while (true) {
            const std::size_t tab = line.find('\t', begin);
            cells.push_back(trim(line.substr(begin, tab - begin)));
            if (tab == std::string::npos) break;
            begin = tab + 1;
        }
    } else {
        std::istringstream in(line);
        for (std::string cell; in >> cell;) cells.push_back(cell);
    }
    return cells;
}

/// A header count hint (nRows=151, "datarows 151"); nullopt and a warning if malformed.
std::optional<std::size_t> parseCount(Table& t, std::size_t lineNo, const std::string& key,
                                      const std::string& value) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
    if (value.empty() || value[0] == '-' || *end != '\0' || errno == ERANGE) {
        t.warnings.push_back(t.source + ":" + std::to_string(lineNo) + ": header " + key + "='" +
                             value + "' is not a whole number; ignored");
        return std::nullopt;
    }
    return static_cast<std::size_t>(n);
}

void checkHint(Table& t, const char* key, std::optional<std::size_t> hint, std::size_t actual,
               const char* what) {
    if (!hint || *hint == actual) return;
    t.warnings.push_back(t.source + ": header says " + key + "=" + std::to_string(*hint) +
                         " but the file has " + std::to_string(actual) + " " + what +
                         "; using the data");
}

}  // namespace

Table readStorage(const std::string& path) {
    return parseStorageText(detail::readText(path), path);
}

Table parseStorageText(const std::string& text, const std::string& path) {
    const std::vector<std::string> lines = detail::splitLines(text);
    Table t;
    t.source = path;
    bool nonBlank = false;
    for (const std::string& line : lines) nonBlank = nonBlank || !trim(line).empty();
    if (!nonBlank) {
        throw InputError(path, 0, "",
                         "file is empty; expected an OpenSim Storage header ending in "
                         "'endheader'");
    }

    std::optional<std::size_t> nRows, nColumns;
    std::size_t k = 0;
    for (; k < lines.size(); ++k) {
        const std::size_t lineNo = k + 1;
        const std::string line = trim(lines[k]);
        if (line == "endheader") break;
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) {
            if (k == 0) {
                t.name = line;
                continue;
            }
            if (line.empty()) continue;
            t.comments.push_back(line);
            // old-style header: "datarows 151", "datacolumns 11"
            const std::vector<std::string> words = splitStorageRow(line);
            if (words.size() == 2 && words[0] == "datarows")
                nRows = parseCount(t, lineNo, words[0], words[1]);
            if (words.size() == 2 && words[0] == "datacolumns")
                nColumns = parseCount(t, lineNo, words[0], words[1]);
            continue;
        }
        const std::string key = trim(line.substr(0, eq));
        const std::string value = trim(line.substr(eq + 1));
        t.header.emplace_back(key, value);
        if (key == "nRows") nRows = parseCount(t, lineNo, key, value);
        if (key == "nColumns") nColumns = parseCount(t, lineNo, key, value);
        if (key == "inDegrees") {
            const std::string v = lowerCase(value);
            if (v != "yes" && v != "no") {
                throw InputError(path, lineNo, "",
                                 "inDegrees must be 'yes' or 'no', found '" + value + "'");
            }
            t.inDegrees = v == "yes";
        }
    }
    if (k == lines.size()) {
        throw InputError(path, lines.size(), "",
                         "no 'endheader' line: reached the end of the file after " +
                             std::to_string(lines.size()) +
                             " lines (an OpenSim Storage header ends with a line 'endheader')");
    }

    const std::size_t endheaderLine = k + 1;
    for (++k; k < lines.size() && trim(lines[k]).empty();) ++k;
    if (k == lines.size()) {
        throw InputError(path, endheaderLine + 1, "",
                         "no column label line after 'endheader' (expected e.g. time<TAB>...)");
    }
    const std::size_t labelLine = k + 1;
    t.labels = splitStorageRow(trim(lines[k]));
    if (t.labels.size() == 1 &&
        (t.labels[0].find(',') != std::string::npos || t.labels[0].find(';') != std::string::npos))
        throw InputError(
            path, labelLine, "",
            std::string("the label line is separated by ") +
                (t.labels[0].find(',') != std::string::npos ? "commas" : "semicolons") +
                "; an OpenSim Storage file (.sto/.mot) separates columns by tabs "
                "(or spaces). Save it with tabs, or name it .csv");
    detail::checkLabels(t, labelLine);
    detail::parseRows(t, lines, k + 1, labelLine, &splitStorageRow);
    checkHint(t, "nRows", nRows, t.rowCount(), "data rows");
    checkHint(t, "nColumns", nColumns, t.columnCount(), "columns");
    return t;
}

void writeStorage(const std::string& path, const std::string& name,
                  const std::vector<std::string>& labels,
                  const std::vector<const std::vector<double>*>& columns, bool inDegrees,
                  const std::vector<std::pair<std::string, std::string>>& extraHeader) {
    const std::size_t rows = detail::checkWritable(path, labels, columns, " \t\r\n");
    if (name.find_first_of("=\r\n") != std::string::npos || trim(name) == "endheader")
        throw SettingError("name", "'" + name + "'",
                           "cannot name a Storage file (no '=', line break or 'endheader')", path);
    for (const auto& [key, value] : extraHeader) {
        const bool reserved =
            key == "version" || key == "nRows" || key == "nColumns" || key == "inDegrees";
        if (reserved || key.empty() || key.find_first_of("=\r\n") != std::string::npos ||
            value.find_first_of("\r\n") != std::string::npos) {
            throw SettingError("extraHeader", "'" + key + "=" + value + "'",
                               "cannot be a header line (a reserved or empty key, '=' in the key "
                               "or a line break)",
                               path);
        }
    }

    std::ofstream out = detail::openForWriting(path);
    out << name << "\nversion=1\nnRows=" << rows << "\nnColumns=" << labels.size()
        << "\ninDegrees=" << (inDegrees ? "yes" : "no") << '\n';
    for (const auto& [key, value] : extraHeader) out << key << '=' << value << '\n';
    out << "endheader\n";
    detail::writeDelimitedAndClose(out, path, labels, columns, rows, '\t');
}

}  // namespace exotendon
