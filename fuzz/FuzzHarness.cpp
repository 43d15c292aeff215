#include "FuzzHarness.h"

#include <cmath>
#include <cstring>
#include <unordered_set>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"

namespace exotendon::fuzz {

namespace {

void require(bool condition, const std::string& what) {
    if (!condition) throw FuzzFailure(what);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// What Table promises (Table.h): a rectangular table of finite numbers, at least two rows,
/// unique non-empty labels, strictly increasing time; numbers re-read bitwise from their text.
void checkTable(const Table& t, const std::string& source) {
    require(t.source == source, "Table::source is not the name given");
    require(!t.labels.empty(), "no labels");
    require(t.labels.size() == t.columns.size(), "label and column counts differ");
    require(t.columnCount() == t.labels.size(), "columnCount() is not the label count");
    const std::size_t rows = t.rowCount();
    require(rows >= 2, "fewer than 2 rows accepted");
    std::unordered_set<std::string> seen;
    for (std::size_t j = 0; j < t.labels.size(); ++j) {
        require(!t.labels[j].empty(), "empty label accepted");
        require(seen.insert(t.labels[j]).second, "duplicate label accepted");
        require(t.columns[j].size() == rows, "ragged columns accepted");
        for (double v : t.columns[j]) {
            require(std::isfinite(v), "non-finite value accepted");
            const double back =
                detail::parseNumber(formatNumber(v), "formatNumber", 1, t.labels[j]);
            require(sameBits(back, v), "formatNumber does not read back bitwise");
        }
    }
    const std::vector<double>& time = t.time();
    for (std::size_t i = 1; i < rows; ++i) require(time[i] > time[i - 1], "time not increasing");
    // Column look-up either finds one column or refuses with an InputError.
    std::vector<std::string> names = {"time",  "ankle_angle_r",   "ankle_angle_r_moment",
                                      "value", "ground_force_vy", ""};
    names.push_back(t.labels.back());
    for (const std::string& name : names) {
        const bool has = t.hasColumn(name);
        try {
            const std::size_t j = t.columnIndex(name);
            require(has && j < t.columns.size(), "columnIndex found a column hasColumn denies");
            require(&t.column(name) == &t.columns[j], "column() differs from columnIndex()");
        } catch (const InputError&) {
            require(!has, "hasColumn found a column columnIndex refuses");
        }
    }
    if (t.headerValue("inDegrees"))
        require(t.inDegrees.has_value(), "inDegrees in the header but not in Table::inDegrees");
}

template <class Parse>
void tryTable(Parse parse, const std::string& text, const std::string& source) {
    Table t;
    try {
        t = parse(text, source);
    } catch (const InputError&) {
        return;  // refused with a message: fine
    }
    checkTable(t, source);
}

}  // namespace

void fuzzTable(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tryTable(parseStorageText, text, "fuzz.sto");
    // (parseCsvText has an overload with the columns that may be unknown: this one)
    tryTable(static_cast<Table (*)(const std::string&, const std::string&)>(parseCsvText), text,
             "fuzz.csv");
    tryTable(parseTableText, text, "fuzz.dat");  // format chosen by content
}

void fuzzModel(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    ModelParams p;
    try {
        p = parseModelJson(text, "fuzz.json");
    } catch (const InputError&) {
        return;
    } catch (const ParameterError&) {
        return;
    }
    // An accepted model writes out as JSON that loads again to the same values.
    const std::string once = modelToJson(p);
    ModelParams q;
    try {
        q = parseModelJson(once, "roundtrip.json");
    } catch (const std::exception& e) {
        throw FuzzFailure(std::string("an accepted model does not reload: ") + e.what());
    }
    require(modelToJson(q) == once, "model does not round-trip through modelToJson");
}

void fuzzOptions(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const std::vector<double> grid = parseStiffnessGrid(text);
        require(!grid.empty() && grid.size() <= 100001, "grid size out of range");
        for (double v : grid)
            require(std::isfinite(v) && v >= 0 && !std::signbit(v) && v <= kMaxStiffnessFraction,
                    "grid value out of range: " + formatNumber(v));
    } catch (const InputError&) {
    }
    try {
        const ClutchEventSpec e = parseClutchEvent(text, "--engage");
        switch (e.kind) {
            case ClutchEventSpec::Kind::Automatic:
                break;
            case ClutchEventSpec::Kind::Percent:
                require(e.value >= 0 && e.value < 100, "percentage out of [0, 100)");
                break;
            case ClutchEventSpec::Kind::Angle:
                require(std::isfinite(e.value) && std::abs(e.value) <= M_PI / 2 + 1e-12,
                        "angle out of +-90 deg");
                break;
        }
    } catch (const InputError&) {
    }
    try {
        const std::vector<double> values = parseNumberList(text, "--heel-strikes");
        std::size_t commas = 0;
        for (char c : text) commas += c == ',';
        require(values.size() == commas + 1, "number list: not one value per comma-separated part");
        for (double v : values) require(std::isfinite(v), "number list: non-finite value");
    } catch (const InputError&) {
    }
}

Target targetByName(const std::string& name) {
    if (name == "table") return &fuzzTable;
    if (name == "model") return &fuzzModel;
    if (name == "options") return &fuzzOptions;
    return nullptr;
}

}  // namespace exotendon::fuzz
