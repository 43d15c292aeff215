#include "exotendon/io/CsvFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace exotendon {

namespace {

std::vector<std::string> splitCsvRow(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        cells.push_back(detail::trim(line.substr(begin, comma - begin)));
        if (comma == std::string::npos) break;
        begin = comma + 1;
    }
    return cells;
}

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        return detail::trim(s.substr(1, s.size() - 2));
    return s;
}

}  // namespace

Table readCsv(const std::string& path) {
    const std::vector<std::string> lines = detail::readLines(path);
    Table t;
    t.source = path;
    t.name = std::filesystem::path(path).stem().string();
    std::size_t k = 0;
    for (; k < lines.size(); ++k) {
        const std::string line = detail::trim(lines[k]);
        if (line.empty()) continue;
        if (line.front() != '#') break;
        t.comments.push_back(detail::trim(line.substr(1)));
    }
    if (k == lines.size()) {
        throw InputError(path, 0, "",
                         lines.empty() || t.comments.empty()
                             ? "file is empty; expected a CSV label line (time first)"
                             : "no label line after the comment lines");
    }
    const std::size_t labelLine = k + 1;
    for (const std::string& label : splitCsvRow(detail::trim(lines[k])))
        t.labels.push_back(unquote(label));
    detail::checkLabels(t, labelLine);
    detail::parseRows(t, lines, k + 1, labelLine, &splitCsvRow);
    return t;
}

void writeCsv(const std::string& path, const std::vector<std::string>& labels,
              const std::vector<const std::vector<double>*>& columns,
              const std::vector<std::string>& comments) {
    const std::size_t rows = detail::checkWritable(path, labels, columns, ",\"\r\n");
    for (const std::string& comment : comments) {
        if (comment.find_first_of("\r\n") != std::string::npos)
            throw std::invalid_argument("writing " + path + ": comment with a line break");
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw InputError(path, 0, "",
                         std::string("cannot open file for writing: ") + std::strerror(errno));
    }
    for (const std::string& comment : comments) out << "# " << comment << '\n';
    for (std::size_t j = 0; j < labels.size(); ++j) out << (j ? "," : "") << labels[j];
    out << '\n';
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t j = 0; j < columns.size(); ++j)
            out << (j ? "," : "") << detail::formatNumber((*columns[j])[i]);
        out << '\n';
    }
    out.close();
    if (!out) throw InputError(path, 0, "", "write failed (disk full?)");
}

}  // namespace exotendon
