// Issue 18, messages that do not mislead: encodings and separators are named, CR-only line
// endings and Excel's `sep=,` line are read, a .mot's angle column is called what it is.
#include <gtest/gtest.h>

#include <string>

#include "exotendon/gait/Trial.h"
#include "exotendon/io/Table.h"

namespace exotendon {
namespace {

std::string messageOf(const std::string& text, const std::string& name) {
    try {
        parseTableText(text, name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

const std::string kCsv = "time,ankle_angle,pf_moment\n0,0,0\n0.1,0.01,1\n0.2,0.02,2\n";

std::string utf16le(const std::string& s) {
    std::string out;
    for (char c : s) out += c, out += '\0';
    return out;
}

// Why: UTF-16 files printed raw bytes.
TEST(IoTextMessages, Utf16And32AreNamed) {
    EXPECT_NE(messageOf("\xFF\xFE" + utf16le(kCsv), "a.csv").find("a.csv: the file is UTF-16 LE"),
              std::string::npos);
    EXPECT_NE(messageOf(std::string("\xFE\xFF\0t", 4), "a.csv").find("UTF-16 BE"),
              std::string::npos);
    EXPECT_NE(messageOf(std::string("\xFF\xFE\0\0t\0\0\0", 8), "a.sto").find("UTF-32 LE"),
              std::string::npos);
    EXPECT_NE(messageOf(utf16le(kCsv), "a.csv").find("UTF-16 LE text without a byte-order mark"),
              std::string::npos);
    std::string utf32;
    for (char c : kCsv) utf32 += c, utf32 += std::string(3, '\0');
    EXPECT_NE(messageOf(utf32, "a.csv").find("UTF-32 LE text without"), std::string::npos);
    EXPECT_NE(
        messageOf(std::string("time,a\n0,1\n\0\0\x01\x02", 15) + std::string(50, 'x'), "a.csv")
            .find("binary data"),
        std::string::npos);
}

// Why: CR-only line endings said "0 data rows".
TEST(IoTextMessages, CrOnlyLineEndingsAreReadWithAWarning) {
    std::string cr = kCsv;
    for (char& c : cr)
        if (c == '\n') c = '\r';
    const Table t = parseTableText(cr, "mac.csv");
    EXPECT_EQ(t.rowCount(), 3u);
    ASSERT_FALSE(t.warnings.empty());
    EXPECT_NE(t.warnings.back().find("CR only"), std::string::npos);
}

// Why: a tab- or semicolon-separated .csv named a "column time<TAB>ankle_angle..."; a `sep=,`
// first line said "empty column label".
TEST(IoTextMessages, SeparatorsAndExcelSepLine) {
    std::string tabs = kCsv, semis = kCsv;
    for (char& c : tabs)
        if (c == ',') c = '\t';
    for (char& c : semis)
        if (c == ',') c = ';';
    EXPECT_NE(messageOf(tabs, "t.csv").find("t.csv:1: the label line is separated by tabs"),
              std::string::npos);
    EXPECT_NE(messageOf(semis, "s.csv").find("separated by semicolons"), std::string::npos);
    EXPECT_EQ(parseTableText("sep=,\n" + kCsv, "excel.csv").rowCount(), 3u);
    EXPECT_EQ(parseTableText("\"sep=,\"\n" + kCsv, "excel.csv").rowCount(), 3u);
    EXPECT_NE(messageOf("sep=;\n" + semis, "e.csv").find("e.csv:1: Excel's 'sep=;' line"),
              std::string::npos);
    EXPECT_NE(messageOf("x\nendheader\n" + kCsv, "c.sto").find("separated by commas"),
              std::string::npos);
}

// Why: a .mot without inDegrees was called a "CSV angle column".
TEST(IoTextMessages, AMotAngleColumnIsNotCalledCsv) {
    const Table mot = parseTableText(
        "walk\nversion=1\nendheader\ntime\tankle_angle_r\n0\t10\n0.1\t20\n0.2\t30\n", "walk.mot");
    try {
        angleInRadians(mot, "ankle_angle_r");
        FAIL() << "degrees taken as radians";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("walk.mot:7, column ankle_angle_r"), std::string::npos) << what;
        EXPECT_NE(what.find("the Storage header has no inDegrees line"), std::string::npos) << what;
        EXPECT_EQ(what.find("CSV"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace exotendon
