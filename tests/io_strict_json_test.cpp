// parseStrictJson (io/StrictJson.h): a key given twice is named by its path from the root, object
// keys joined by '.', array elements by index, as the design and model files name their fields.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "exotendon/core/Errors.h"
#include "exotendon/io/StrictJson.h"

namespace exotendon {
namespace {

/// The path parseStrictJson reports for the key given twice in `text` ("" if none is).
std::string pathOfKeyGivenTwice(const std::string& text) {
    std::string path;
    try {
        parseStrictJson(text, "t.json", [](const std::string& p) { throw std::runtime_error(p); });
    } catch (const std::runtime_error& e) {
        path = e.what();
    }
    return path;
}

TEST(IoStrictJson, KeyGivenTwiceIsNamedByItsPath) {
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": 1, "a": 2})"), "a");
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": {"b": {"c": 1, "c": 2}}})"), "a.b.c");
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": [{"x": 1, "x": 2}]})"), "a[0].x");
    // scalars and containers before it count as elements
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": [1, "s", [2, 3], {}, {"x": 1, "x": 2}]})"), "a[4].x");
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": [[{"y": 0}], [{}, {"y": 1, "y": 2}]]})"), "a[1][1].y");
    EXPECT_EQ(pathOfKeyGivenTwice(R"([{"k": 1}, {"k": 1, "k": 2}])"), "[1].k");
    // the same key in sibling objects, and after an array closes, is not a repeat
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": [{"x": 1}, {"x": 2}], "b": {"x": 3}, "c": [1]})"), "");
    EXPECT_EQ(pathOfKeyGivenTwice(R"({"a": [1, 2], "b": {"c": 1, "c": 2}})"), "b.c");
}

TEST(IoStrictJson, SyntaxErrorNamesLineAndColumn) {
    try {
        parseStrictJson("{\n  \"a\": 1,\n  \"b\": ]\n}", "bad.json", [](const std::string&) {});
        FAIL() << "accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
        EXPECT_NE(what.find("JSON syntax error"), std::string::npos) << what;
        EXPECT_EQ(e.line(), 3u) << what;
    }
}

}  // namespace
}  // namespace exotendon
