#pragma once
/// @file
/// The fuzz entry points, one per parser. Each takes arbitrary bytes, feeds them to the parser
/// and checks what it returns. A parser may refuse its input only with the project's own errors
/// (InputError, ParameterError); any other exception, a crash, or a result that breaks a
/// documented invariant is a bug. Invariant violations throw FuzzFailure.
///
/// The libFuzzer targets (fuzz/fuzz_<name>.cpp, cmake/Fuzz.cmake, clang only) call these, and so
/// does tests/fuzz_regressions_test.cpp (the normal build), which replays every file in
/// fuzz/regressions/<name>/.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace exotendon::fuzz {

/// A documented invariant of a parser's result does not hold.
class FuzzFailure : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

/// parseStorageText, parseCsvText and parseTableText (io/Table.h) on the same bytes.
void fuzzTable(const std::uint8_t* data, std::size_t size);
/// parseModelJson (io/ModelFile.h); an accepted model must round-trip through modelToJson.
void fuzzModel(const std::uint8_t* data, std::size_t size);
/// parseStiffnessGrid, parseClutchEvent and parseNumberList (io/OptionParsing.h).
void fuzzOptions(const std::uint8_t* data, std::size_t size);

/// A target by name ("table", "model", "options"); nullptr if unknown.
using Target = void (*)(const std::uint8_t*, std::size_t);
Target targetByName(const std::string& name);

}  // namespace exotendon::fuzz
