#include "exotendon/io/Table.h"

#include <fcntl.h>
#include <locale.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unordered_map>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Text.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/StorageFile.h"

namespace exotendon {

namespace {

constexpr std::size_t kMaxListed = 40;

std::string listColumns(const std::vector<std::string>& labels) {
    std::string out;
    const std::size_t n = std::min(labels.size(), kMaxListed);
    for (std::size_t j = 0; j < n; ++j) out += (j ? ", " : "") + labels[j];
    if (labels.size() > n) {
        out += ", ... (" + std::to_string(labels.size() - n) + " more, " +
               std::to_string(labels.size()) + " columns in all)";
    }
    return out;
}

/// The segment before the last one of an OpenSim 4 path ("/a/b/coord/value" -> "coord").
std::string coordinateSegment(const std::string& label) {
    const std::size_t last = label.rfind('/');
    if (last == std::string::npos || last == 0) return "";
    const std::size_t prev = label.rfind('/', last - 1);
    if (prev == std::string::npos) return "";
    return label.substr(prev + 1, last - prev - 1);
}

/// Column indices matching userName, from the most specific rule that matches anything: the
/// exact label; else OpenSim 4 path labels ending in `/userName`; else the coordinate's
/// `.../userName/value` (never its `/speed` or `/accel`: a speed is not the coordinate). An exact
/// short label beside a path label of the same name (`ankle_angle_r` and
/// `/jointset/ankle_r/ankle_angle_r/value`) gives both: ambiguous, refused by columnIndex.
std::vector<std::size_t> findColumns(const std::vector<std::string>& labels,
                                     const std::string& userName) {
    std::vector<std::size_t> exact, suffix, value;
    for (std::size_t j = 0; j < labels.size(); ++j) {
        const std::string& label = labels[j];
        if (label == userName) exact.push_back(j);
        if (userName.empty() || label.empty() || label.front() != '/' || label == userName)
            continue;
        if (endsWith(label, "/" + userName)) suffix.push_back(j);
        if (coordinateSegment(label) == userName && endsWith(label, "/value")) value.push_back(j);
    }
    if (!exact.empty()) {
        // a short label and a path label of the same coordinate or force: both, ambiguous
        std::vector<std::size_t> all = exact;
        for (const std::vector<std::size_t>* tier : {&suffix, &value})
            for (std::size_t j : *tier)
                if (std::find(all.begin(), all.end(), j) == all.end()) all.push_back(j);
        return all;
    }
    for (auto* tier : {&suffix, &value})
        if (!tier->empty()) return *tier;
    return {};
}

#if defined(__GLIBC__)
double strtodC(const char* begin, char** end) {
    static const locale_t cLocale = newlocale(LC_ALL_MASK, "C", locale_t(nullptr));
    return strtod_l(begin, end, cLocale);
}
#else
double strtodC(const char* begin, char** end) { return std::strtod(begin, end); }
#endif

}  // namespace

std::size_t Table::columnIndex(const std::string& userName) const {
    const std::vector<std::size_t> found = findColumns(labels, userName);
    if (found.size() == 1) return found.front();
    if (found.empty()) {
        // a coordinate's state variables other than its value are not the coordinate
        std::vector<std::string> others;
        for (const std::string& label : labels)
            if (!userName.empty() && !label.empty() && label.front() == '/' &&
                coordinateSegment(label) == userName)
                others.push_back(label);
        const std::string hint = others.empty()
                                     ? ""
                                     : " ('" + userName + "' matches only " + listColumns(others) +
                                           ", not the coordinate's value: a '.../" + userName +
                                           "/value' column is needed, or give the full label)";
        throw InputError(
            source, 0, userName,
            "no column '" + userName + "'" + hint + "; the columns are: " + listColumns(labels));
    }
    std::vector<std::string> candidates;
    for (std::size_t j : found) candidates.push_back(labels[j]);
    const bool shortAndPath = labels[found.front()] == userName;
    throw InputError(source, 0, userName,
                     "column name '" + userName +
                         "' is ambiguous; it matches: " + listColumns(candidates) +
                         (shortAndPath ? " (a short label and a full-path label of the same "
                                         "name: keep one column, or type the full path label)"
                                       : " (type the full label)"));
}

bool Table::hasColumn(const std::string& userName) const {
    return findColumns(labels, userName).size() == 1;
}

const std::vector<double>& Table::column(const std::string& userName) const {
    return columns.at(columnIndex(userName));
}

const std::vector<double>& Table::time() const {
    if (columns.empty()) throw InputError(source, 0, "", "the table has no columns (no time)");
    return columns.front();
}

std::optional<std::string> Table::headerValue(const std::string& key) const {
    std::optional<std::string> value;
    for (const auto& [k, v] : header)
        if (k == key) value = v;
    return value;
}

void checkTimeSteps(const Table& t) {
    const std::vector<double>& time = t.time();
    if (time.size() < 3) return;
    std::vector<double> steps(time.size() - 1);
    for (std::size_t i = 1; i < time.size(); ++i) steps[i - 1] = time[i] - time[i - 1];
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    auto line = [&](std::size_t i) { return i < t.rowLines.size() ? t.rowLines[i] : i + 1; };
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (steps[i] >= kMinStepFraction * median) continue;
        throw InputError(t.source, line(i + 1), t.labels.front(),
                         "time " + formatNumber(time[i + 1]) + " is only " +
                             formatValue("%.3g", steps[i]) + " s after " + formatNumber(time[i]) +
                             " on line " + std::to_string(line(i)) + ", less than " +
                             formatNumber(kMinStepFraction) + " of the median step (" +
                             formatValue("%.6g", median) +
                             " s): a duplicated or jittered frame? Remove the row (or resample "
                             "output of a variable-step integrator to a uniform grid)");
    }
}

namespace {
Table parseTableByExtension(const std::string& text, const std::string& source);
}  // namespace

Table readTable(const std::string& path) { return parseTableText(detail::readText(path), path); }

Table parseTableText(const std::string& raw, const std::string& source) {
    detail::checkTextEncoding(raw, source);
    // CR-only line endings (old Mac): without one LF the whole file would be one line.
    const bool crOnly = raw.find('\n') == std::string::npos && raw.find('\r') != std::string::npos;
    std::string converted;
    if (crOnly) {
        converted = raw;
        std::replace(converted.begin(), converted.end(), '\r', '\n');
    }
    const std::string& text = crOnly ? converted : raw;
    Table t = parseTableByExtension(text, source);
    if (crOnly)
        t.warnings.push_back(source +
                             ": the lines end in CR only (old Mac line endings); read as line "
                             "breaks. Convert the file to LF or CRLF endings");
    return t;
}

namespace {
Table parseTableByExtension(const std::string& text, const std::string& source) {
    const std::string ext = lowerCase(std::filesystem::path(source).extension().string());
    if (ext == ".sto" || ext == ".mot") return parseStorageText(text, source);
    if (ext == ".csv" || ext == ".txt") return parseCsvText(text, source);
    for (const std::string& line : detail::splitLines(text))
        if (trim(line) == "endheader") return parseStorageText(text, source);
    return parseCsvText(text, source);
}
}  // namespace

namespace detail {

std::string readText(const std::string& path) {
    // stat before open: a FIFO would block the open, a device would be read forever.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw InputError(path, 0, "",
                         std::string("cannot open file for reading: ") + std::strerror(errno));
    auto checkKind = [&](const struct stat& s) {
        if (S_ISDIR(s.st_mode)) throw InputError(path, 0, "", "is a folder, expected a file");
        if (!S_ISREG(s.st_mode)) {
            const char* kind = S_ISCHR(s.st_mode)    ? "a character device"
                               : S_ISBLK(s.st_mode)  ? "a block device"
                               : S_ISFIFO(s.st_mode) ? "a FIFO (named pipe)"
                               : S_ISSOCK(s.st_mode) ? "a socket"
                                                     : "not a file";
            throw InputError(path, 0, "",
                             std::string("is ") + kind +
                                 ", not a regular file; inputs are read from regular files only");
        }
        if (static_cast<std::uint64_t>(s.st_size) > kMaxInputBytes)
            throw InputError(path, 0, "",
                             "is " + formatValue("%.1f", static_cast<double>(s.st_size) / 1e9) +
                                 " GB; input files above " +
                                 formatValue("%.1f", static_cast<double>(kMaxInputBytes) / 1e9) +
                                 " GB are refused (split or downsample the trial)");
    };
    checkKind(st);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw InputError(path, 0, "",
                         std::string("cannot open file for reading: ") + std::strerror(errno));
    struct Close {
        int fd;
        ~Close() { ::close(fd); }
    } close{fd};
    if (::fstat(fd, &st) != 0) throw InputError(path, 0, "", "cannot examine the file");
    checkKind(st);  // the file might have been swapped between stat and open
    std::string text;
    text.reserve(static_cast<std::size_t>(st.st_size));
    char buffer[65536];
    while (true) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            throw InputError(path, 0, "", std::string("read error: ") + std::strerror(errno));
        }
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > kMaxInputBytes)
            throw InputError(path, 0, "", "grew beyond the input size limit while being read");
    }
    return text;
}

void checkTextEncoding(const std::string& text, const std::string& path) {
    auto startsWith = [&](const char* bom, std::size_t n) {
        return text.size() >= n && text.compare(0, n, bom, n) == 0;
    };
    const char* encoding = startsWith("\xFF\xFE\x00\x00", 4)   ? "UTF-32 LE"
                           : startsWith("\x00\x00\xFE\xFF", 4) ? "UTF-32 BE"
                           : startsWith("\xFF\xFE", 2)         ? "UTF-16 LE"
                           : startsWith("\xFE\xFF", 2)         ? "UTF-16 BE"
                                                               : nullptr;
    if (encoding)
        throw InputError(path, 0, "",
                         std::string("the file is ") + encoding +
                             " text (its byte-order mark says so); save it as UTF-8 or ASCII");
    const std::size_t first = text.find('\0');
    if (first == std::string::npos) return;
    // Without a byte-order mark: where the NUL bytes sit tells UTF-16/32 from binary data.
    const std::size_t n = std::min<std::size_t>(text.size(), 4096) & ~std::size_t(3);
    std::size_t nul[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) nul[i % 4] += text[i] == '\0';
    const std::size_t quarter = n / 4;
    std::string what = "binary data, not text";
    if (quarter > 0) {
        const auto mostly = [&](std::size_t k) { return nul[k] * 10 >= quarter * 9; };
        const auto rarely = [&](std::size_t k) { return nul[k] * 10 <= quarter; };
        if (mostly(1) && mostly(2) && mostly(3) && rarely(0))
            what = "UTF-32 LE text without a byte-order mark";
        else if (mostly(0) && mostly(1) && mostly(2) && rarely(3))
            what = "UTF-32 BE text without a byte-order mark";
        else if (mostly(1) && mostly(3) && rarely(0) && rarely(2))
            what = "UTF-16 LE text without a byte-order mark";
        else if (mostly(0) && mostly(2) && rarely(1) && rarely(3))
            what = "UTF-16 BE text without a byte-order mark";
    }
    throw InputError(path, 0, "",
                     "holds NUL bytes (the first at byte " + std::to_string(first + 1) +
                         "): it looks like " + what + "; save it as UTF-8 or ASCII text");
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        begin = end + 1;
    }
    if (!lines.empty() && lines.front().rfind("\xEF\xBB\xBF", 0) == 0) lines.front().erase(0, 3);
    return lines;
}

std::vector<std::string> readLines(const std::string& path) { return splitLines(readText(path)); }

double parseNumber(const std::string& cell, const std::string& file, std::size_t line,
                   const std::string& column) {
    if (cell.empty()) throw InputError(file, line, column, "empty cell, expected a number");
    char* end = nullptr;
    const double value = strtodC(cell.c_str(), &end);
    if (end != cell.c_str() + cell.size() || std::isspace(static_cast<unsigned char>(cell[0]))) {
        throw InputError(file, line, column, "'" + cell + "' is not a number");
    }
    if (!std::isfinite(value)) {
        throw InputError(file, line, column,
                         "value '" + cell + "' is not finite; NaN and infinite values are refused");
    }
    return value;
}

void checkLabels(const Table& t, std::size_t labelLine) {
    // A line of only vertical tabs or form feeds is not blank to trim() but splits into nothing.
    if (t.labels.empty())
        throw InputError(t.source, labelLine, "", "no column labels (expected time first)");
    std::unordered_map<std::string, std::size_t> seen;
    for (std::size_t j = 0; j < t.labels.size(); ++j) {
        const std::string& label = t.labels[j];
        if (label.empty()) {
            throw InputError(t.source, labelLine, std::to_string(j + 1),
                             "empty column label (column " + std::to_string(j + 1) + ")");
        }
        const auto [it, inserted] = seen.emplace(label, j);
        if (!inserted) {
            throw InputError(t.source, labelLine, label,
                             "duplicate column label '" + label + "' (columns " +
                                 std::to_string(it->second + 1) + " and " + std::to_string(j + 1) +
                                 ")");
        }
    }
}

void parseRows(Table& t, const std::vector<std::string>& lines, std::size_t first,
               std::size_t labelLine, std::vector<std::string> (*split)(const std::string& line)) {
    parseRows(t, lines, first, labelLine, split, {});
}

void parseRows(Table& t, const std::vector<std::string>& lines, std::size_t first,
               std::size_t labelLine, std::vector<std::string> (*split)(const std::string& line),
               const std::vector<std::string>& unknownable) {
    const std::size_t n = t.labels.size();
    t.columns.assign(n, {});
    std::vector<bool> mayBeUnknown(n, false);  // never the time (column 0)
    for (std::size_t j = 1; j < n; ++j)
        mayBeUnknown[j] =
            std::find(unknownable.begin(), unknownable.end(), t.labels[j]) != unknownable.end();
    std::vector<std::size_t> rowLines;
    std::size_t blankInside = 0;  // line of a blank line followed by data
    std::size_t lastBlank = 0;
    for (std::size_t k = first; k < lines.size(); ++k) {
        const std::size_t lineNo = k + 1;
        const std::string line = trim(lines[k]);
        if (line.empty()) {
            lastBlank = lineNo;
            continue;
        }
        if (lastBlank && !blankInside) blankInside = lastBlank;
        const std::vector<std::string> cells = split(line);
        if (cells.size() != n) {
            throw InputError(t.source, lineNo, "",
                             "row has " + std::to_string(cells.size()) + " values, expected " +
                                 std::to_string(n) + " (one per column label on line " +
                                 std::to_string(labelLine) + ")");
        }
        for (std::size_t j = 0; j < n; ++j)
            t.columns[j].push_back(cells[j].empty() && mayBeUnknown[j]
                                       ? kUnknownCell
                                       : parseNumber(cells[j], t.source, lineNo, t.labels[j]));
        rowLines.push_back(lineNo);
    }
    t.rowLines = rowLines;
    if (blankInside) {
        t.warnings.push_back(t.source + ":" + std::to_string(blankInside) +
                             ": blank line between data rows (skipped)");
    }
    if (rowLines.size() < 2) {
        throw InputError(
            t.source, rowLines.empty() ? labelLine : rowLines.front(), "",
            "found " + std::to_string(rowLines.size()) + " data row(s), at least 2 are needed");
    }
    const std::vector<double>& time = t.columns.front();
    for (std::size_t i = 1; i < time.size(); ++i) {
        if (time[i] > time[i - 1]) continue;
        const std::string what = time[i] == time[i - 1] ? "duplicate time " : "time decreases: ";
        // the first column is the time; where another column is labelled so, say that instead
        std::string hint;
        for (std::size_t j = 1; j < t.labels.size(); ++j) {
            if (lowerCase(t.labels[j]) == "time" && t.labels.front() != t.labels[j])
                hint = " (the first column is taken as the time; '" + t.labels[j] + "' is column " +
                       std::to_string(j + 1) + ": put it first)";
        }
        throw InputError(t.source, rowLines[i], t.labels.front(),
                         what + formatNumber(time[i]) + " on line " + std::to_string(rowLines[i]) +
                             " after " + formatNumber(time[i - 1]) + " on line " +
                             std::to_string(rowLines[i - 1]) + "; time must increase strictly" +
                             hint);
    }
}

std::size_t checkWritable(const std::string& path, const std::vector<std::string>& labels,
                          const std::vector<const std::vector<double>*>& columns,
                          const std::string& forbidden) {
    if (labels.size() != columns.size() || labels.empty()) {
        throw SettingError("labels", std::to_string(labels.size()) + " labels",
                           "expected one per column of {columns} (" +
                               std::to_string(columns.size()) + "), at least one",
                           path);
    }
    for (std::size_t j = 0; j < columns.size(); ++j) {
        if (labels[j].empty() || labels[j].find_first_of(forbidden) != std::string::npos) {
            throw SettingError("labels", "'" + labels[j] + "'",
                               "a column label must be non-empty, without a character the format "
                               "cannot hold",
                               path);
        }
        if (!columns[j] || columns[j]->size() != columns.front()->size()) {
            throw SettingError("columns", labels[j],
                               "the column is missing or has another length than the first", path);
        }
    }
    const std::size_t rows = columns.front()->size();
    for (std::size_t j = 0; j < columns.size(); ++j) {
        for (std::size_t i = 0; i < rows; ++i) {
            if (std::isfinite((*columns[j])[i])) continue;
            throw NumericalError("refusing to write " + path + ": column '" + labels[j] +
                                 "', row " + std::to_string(i + 1) + " is " +
                                 formatNumber((*columns[j])[i]) +
                                 " (non-finite values are never written)");
        }
    }
    return rows;
}

std::ofstream openForWriting(const std::string& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw InputError(path, 0, "",
                         std::string("cannot open file for writing: ") + std::strerror(errno));
    }
    return out;
}

void writeDelimitedAndClose(std::ofstream& out, const std::string& path,
                            const std::vector<std::string>& labels,
                            const std::vector<const std::vector<double>*>& columns,
                            std::size_t rows, char separator) {
    for (std::size_t j = 0; j < labels.size(); ++j) {
        if (j) out << separator;
        out << labels[j];
    }
    out << '\n';
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t j = 0; j < columns.size(); ++j) {
            if (j) out << separator;
            out << formatNumber((*columns[j])[i]);
        }
        out << '\n';
    }
    out.close();
    if (!out) throw InputError(path, 0, "", "write failed (disk full?)");
}

}  // namespace detail

}  // namespace exotendon
