#pragma once
/// @file
/// The project's exception types. Every layer throws one of these; the app catches them once and
/// turns them into a message and an exit code (input 2, model parameter 3, numerical 4, another run
/// replaced the output folder 1; a signal exits 128 + its number).

#include <stdexcept>
#include <string>
#include <vector>

namespace exotendon {

/// Warnings collected while reading or computing (never fatal); shown to the user and written to
/// summary.json.
using Warnings = std::vector<std::string>;

/// Bad user input: a file that cannot be read, a malformed row, a missing column, a bad option.
/// what() names the file, the line (1-based, 0 if not applicable), the column (name or 1-based
/// index) and what was expected.
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, std::size_t line, std::string column, const std::string& message)
        : std::runtime_error(format(file, line, column, message)),
          file_(std::move(file)),
          line_(line),
          column_(std::move(column)) {}
    /// An error about an option or a value that is not in a file.
    explicit InputError(const std::string& message) : InputError("", 0, "", message) {}

    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }
    const std::string& column() const { return column_; }

  private:
    static std::string format(const std::string& file, std::size_t line, const std::string& column,
                              const std::string& message) {
        std::string where = file;
        if (line > 0) where += (where.empty() ? "line " : ":") + std::to_string(line);
        if (!column.empty()) where += (where.empty() ? "column " : ", column ") + column;
        return where.empty() ? message : where + ": " + message;
    }
    std::string file_;
    std::size_t line_;
    std::string column_;
};

/// A model parameter that is missing, of the wrong type or non-physical. what() names the key
/// (e.g. "muscle.max_isometric_force_N") and the file when known.
class ModelParameterError : public std::runtime_error {
  public:
    ModelParameterError(std::string key, const std::string& message, const std::string& file = "")
        : std::runtime_error((file.empty() ? "" : file + ": ") + "model parameter '" + key +
                             "': " + message),
          key_(std::move(key)) {}
    const std::string& key() const { return key_; }

  private:
    std::string key_;
};

/// A numerical failure (integrator, root finding, non-finite result): what() gives the time and
/// the state where it happened.
class NumericalError : public std::runtime_error {
  public:
    explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

/// Another run replaced the output folder while this one was computing: this run's result was
/// discarded and the other run's kept (exit 1, not bad input). what() names the folder.
class ConcurrentWriteError : public std::runtime_error {
  public:
    explicit ConcurrentWriteError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace exotendon
