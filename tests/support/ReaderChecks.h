#pragma once
// Checks shared by the Storage and CSV reader tests: what error a malformed file gives, and
// bitwise equality of doubles.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"

namespace exotendon::test {

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

inline bool sameBits(double a, double b) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

/// Runs read(path) and returns the InputError it must throw.
template <class Reader>
InputError readerError(Reader read, const std::string& path) {
    try {
        read(path);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for " << path;
    return InputError("none");
}

/// A malformed file and the error it must give.
struct BadFileCase {
    const char* file;      ///< name under the test-data folder
    std::size_t line;      ///< expected 1-based line (0: none)
    const char* column;    ///< expected column ("" if none)
    const char* fragment;  ///< part of the message
};

/// Each case read by `read` (on path(file)) gives an InputError with that file, line, column and
/// message fragment.
template <class Reader, class PathOf>
void expectBadFiles(Reader read, PathOf path, const std::vector<BadFileCase>& cases) {
    for (const BadFileCase& c : cases) {
        SCOPED_TRACE(c.file);
        const InputError e = readerError(read, path(c.file));
        EXPECT_EQ(e.file(), path(c.file));
        EXPECT_EQ(e.line(), c.line);
        EXPECT_EQ(e.column(), c.column);
        EXPECT_TRUE(contains(e.what(), c.fragment)) << e.what();
    }
}

}  // namespace exotendon::test
