#include "exotendon/io/CsvFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Text.h"

namespace exotendon {

namespace {

std::vector<std::string> splitCsvRow(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        cells.push_back(trim(line.substr(begin, comma - begin)));
        if (comma == std::string::npos) break;
        begin = comma + 1;
    }
    return cells;
}

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        return trim(s.substr(1, s.size() - 2));
    return s;
}

}  // namespace

Table readCsv(const std::string& path) { return parseCsvText(detail::readText(path), path); }

Table readCsv(const std::string& path, const std::vector<std::string>& unknownable) {
    return parseCsvText(detail::readText(path), path, unknownable);
}

Table parseCsvText(const std::string& text, const std::string& path) {
    return parseCsvText(text, path, {});
}

Table parseCsvText(const std::string& text, const std::string& path,
                   const std::vector<std::string>& unknownable) {
    const std::vector<std::string> lines = detail::splitLines(text);
    Table t;
    t.source = path;
    t.name = std::filesystem::path(path).stem().string();
    std::size_t k = 0;
    for (; k < lines.size(); ++k) {
        const std::string line = trim(lines[k]);
        if (line.empty()) continue;
        if (line.front() != '#') break;
        t.comments.push_back(trim(line.substr(1)));
    }
    if (k == lines.size()) {
        throw InputError(path, 0, "",
                         lines.empty() || t.comments.empty()
                             ? "file is empty; expected a CSV label line (time first)"
                             : "no label line after the comment lines");
    }
    // Excel's first line `sep=,` names the separator: accepted for commas, else named.
    std::string first = unquote(trim(lines[k]));
    if (first.rfind("sep=", 0) == 0) {
        const std::string sep = first.substr(4);
        if (sep != ",")
            throw InputError(path, k + 1, "",
                             "Excel's '" + first + "' line says the values are separated by " +
                                 (sep == ";"                   ? std::string("semicolons")
                                  : sep == "\t" || sep.empty() ? std::string("tabs")
                                                               : "'" + sep + "'") +
                                 "; this reader needs commas (save as comma-separated CSV)");
        for (++k; k < lines.size() && trim(lines[k]).empty();) ++k;
        if (k == lines.size())
            throw InputError(path, 0, "", "no label line after the 'sep=,' line");
    }
    const std::size_t labelLine = k + 1;
    const std::string labelText = trim(lines[k]);
    for (const std::string& label : splitCsvRow(labelText)) t.labels.push_back(unquote(label));
    if (t.labels.size() == 1) {
        // one label: perhaps another separator
        const char* found = labelText.find('\t') != std::string::npos  ? "tabs"
                            : labelText.find(';') != std::string::npos ? "semicolons"
                                                                       : nullptr;
        if (found)
            throw InputError(path, labelLine, "",
                             std::string("the label line is separated by ") + found +
                                 ", not commas; a .csv needs commas" +
                                 (std::string(found) == "tabs"
                                      ? " (save it as comma-separated, or as an OpenSim .sto)"
                                      : " and decimal points (save it as comma-separated with "
                                        "'.' as the decimal mark)"));
    }
    detail::checkLabels(t, labelLine);
    detail::parseRows(t, lines, k + 1, labelLine, &splitCsvRow, unknownable);
    return t;
}

void writeCsv(const std::string& path, const std::vector<std::string>& labels,
              const std::vector<const std::vector<double>*>& columns,
              const std::vector<std::string>& comments) {
    const std::size_t rows = detail::checkWritable(path, labels, columns, ",\"\r\n");
    for (const std::string& comment : comments) {
        if (comment.find_first_of("\r\n") != std::string::npos)
            throw SettingError("comments", "'" + comment + "'",
                               "cannot be written: a comment is one line", path);
    }
    std::ofstream out = detail::openForWriting(path);
    for (const std::string& comment : comments) out << "# " << comment << '\n';
    detail::writeDelimitedAndClose(out, path, labels, columns, rows, ',');
}

}  // namespace exotendon
