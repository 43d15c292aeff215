#pragma once
/// @file
/// The project's exception types, all derived from exotendon::Error: InputError (a bad file, array
/// or setting: SettingError), ParameterError (a bad model parameter), NumericalError, and
/// ConcurrentWriteError. Every layer throws one of these for a failure of its input, parameters or
/// numerics (scripts/check_throws.py allows a std:: exception only for a violated internal
/// invariant); the app catches them once and turns them into a message and an exit code (input 2,
/// model parameter 3, numerical 4, another run replaced the output folder 1; a signal exits 128 +
/// its number).

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace exotendon {

/// Warnings collected while reading or computing (never fatal); shown to the user and written to
/// summary.json.
using Warnings = std::vector<std::string>;

/// The base of every exception of the library: catch it to catch them all. what() is the whole
/// message (what failed, where, what was expected).
class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad user input: a file that cannot be read, a malformed row, a missing column, a bad option.
/// what() names the file, the line (1-based, 0 if not applicable), the column (name or 1-based
/// index) and what was expected.
class InputError : public Error {
  public:
    InputError(std::string file, std::size_t line, std::string column, const std::string& message)
        : Error(format(file, line, column, message)),
          file_(std::move(file)),
          line_(line),
          column_(std::move(column)) {}
    /// An error about an option or a value that is not in a file.
    explicit InputError(const std::string& message) : InputError("", 0, "", message) {}

    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }
    const std::string& column() const { return column_; }

  protected:
    /// "file:line, column c: message" (the parts that are given)
    static std::string format(const std::string& file, std::size_t line, const std::string& column,
                              const std::string& message) {
        std::string where = file;
        if (line > 0) where += (where.empty() ? "line " : ":") + std::to_string(line);
        if (!column.empty()) where += (where.empty() ? "column " : ", column ") + column;
        return where.empty() ? message : where + ": " + message;
    }

  private:
    std::string file_;
    std::size_t line_;
    std::string column_;
};

/// `text` with every `{name}` placeholder of a library parameter written as nameOf(name): library
/// messages and warnings name parameters this way (SettingError), the program renders them as
/// its options, files and reports as the plain names.
inline std::string renderParameterNames(
    const std::string& text, const std::function<std::string(const std::string&)>& nameOf) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const std::size_t close = text[i] == '{' ? text.find('}', i) : std::string::npos;
        if (close == std::string::npos) {
            out += text[i];
            continue;
        }
        out += nameOf(text.substr(i + 1, close - i - 1));
        i = close;
    }
    return out;
}

/// renderParameterNames with the plain names.
inline std::string plainParameterNames(const std::string& text) {
    return renderParameterNames(text, [](const std::string& name) { return name; });
}

/// Bad value of a setting of the library (a field of an options struct or a function argument,
/// named as in the code: `resample`, `maxEvaluations`, `engage`, …), or bad input whose remedy
/// names one (e.g. "… or give heel strikes instead of {periodic}"). The library does not know the
/// program's option names: its message names parameters as `{name}` placeholders, what() writes
/// them as the names (e.g. "resample = 2: needs at least 4 points per stride"), and a program
/// writes them as its own options with render() (e.g. "--resample 2: …"). A SettingError is an
/// InputError (a bad setting is bad input, exit 2); a bad model parameter is a ParameterError.
class SettingError : public InputError {
  public:
    /// `parameter` at fault (may be empty: a message that only names others), its `value` as
    /// text, and `message` with `{name}` placeholders for any parameter it names; `file` (and the
    /// `line`, `column`) when the error is about one.
    SettingError(std::string parameter, std::string value, std::string message,
                 const std::string& file = "", std::size_t line = 0, const std::string& column = "")
        : InputError(file, line, column, renderText(parameter, value, message, plainName)),
          parameter_(std::move(parameter)),
          value_(std::move(value)),
          message_(std::move(message)) {}

    const std::string& parameter() const { return parameter_; }
    const std::string& value() const { return value_; }

    /// The message with every parameter written as nameOf(name) (the parameter at fault first,
    /// followed by its value), prefixed by the file, line and column when there are.
    std::string render(const std::function<std::string(const std::string&)>& nameOf) const {
        return format(file(), line(), column(), renderText(parameter_, value_, message_, nameOf));
    }

  private:
    static std::string plainName(const std::string& name) { return name; }
    static std::string renderText(const std::string& parameter, const std::string& value,
                                  const std::string& message,
                                  const std::function<std::string(const std::string&)>& nameOf) {
        const std::string text = renderParameterNames(message, nameOf);
        if (parameter.empty()) return text;
        const std::string name = nameOf(parameter);
        // a flag reads "--resample 2"; a parameter name "resample = 2"
        const std::string head = value.empty()              ? name
                                 : name.rfind("--", 0) == 0 ? name + " " + value
                                                            : name + " = " + value;
        return head + ": " + text;
    }

    std::string parameter_, value_, message_;
};

/// A model parameter that is missing, of the wrong type or non-physical. what() names the key
/// (e.g. "muscle.max_isometric_force_N") and the file when known.
class ParameterError : public Error {
  public:
    ParameterError(std::string key, const std::string& message, const std::string& file = "")
        : Error((file.empty() ? "" : file + ": ") + "model parameter '" + key + "': " + message),
          key_(std::move(key)) {}
    const std::string& key() const { return key_; }

  private:
    std::string key_;
};

/// A numerical failure (integrator, root finding, non-finite result): what() gives the time and
/// the state where it happened.
class NumericalError : public Error {
  public:
    explicit NumericalError(const std::string& message) : Error(message) {}
};

/// Another run replaced the output folder while this one was computing: this run's result was
/// discarded and the other run's kept (exit 1, not bad input). what() names the folder.
class ConcurrentWriteError : public Error {
  public:
    explicit ConcurrentWriteError(const std::string& message) : Error(message) {}
};

/// The former name of ParameterError (deprecated: use ParameterError).
using ModelParameterError = ParameterError;

}  // namespace exotendon
