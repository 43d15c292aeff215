#pragma once
/// @file
/// JSON input files read strictly (the model file, the design file): a key given twice in one
/// object is refused (nlohmann keeps the last silently) and a syntax error names its line and
/// column.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace exotendon {

/// How parseStrictJson writes the path of a key given twice.
enum class JsonKeyPath {
    Objects,        ///< the enclosing objects' keys: "a.x" for {"a": [{"x": 1, "x": 2}]}
    ObjectsArrays,  ///< an array adds a level with an empty key: "a..x" for the same text
};

/// `text` (read from `file`) as ordered JSON. A key given twice in one object calls
/// `twice(path)` (the dotted path of the key from the root, written as `paths` says), which
/// throws the caller's error. A syntax error throws InputError(file, line, column, "JSON syntax
/// error: ..."); other nlohmann exceptions pass through.
nlohmann::ordered_json parseStrictJson(const std::string& text, const std::string& file,
                                       const std::function<void(const std::string&)>& twice,
                                       JsonKeyPath paths);

}  // namespace exotendon
