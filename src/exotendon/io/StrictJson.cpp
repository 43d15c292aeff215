#include "exotendon/io/StrictJson.h"

#include <algorithm>
#include <set>
#include <vector>

#include "exotendon/core/Errors.h"

namespace exotendon {

nlohmann::ordered_json parseStrictJson(const std::string& text, const std::string& file,
                                       const std::function<void(const std::string&)>& twice,
                                       JsonKeyPath paths) {
    using Json = nlohmann::ordered_json;
    struct Frame {
        std::string path;
        std::set<std::string> keys;
        std::string lastKey;
    };
    const bool arrays = paths == JsonKeyPath::ObjectsArrays;
    std::vector<Frame> stack;
    const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        if (event == E::object_start || (arrays && event == E::array_start)) {
            std::string path;
            if (!stack.empty()) {
                const Frame& parent = stack.back();
                path = parent.path.empty() ? parent.lastKey : parent.path + "." + parent.lastKey;
            }
            stack.push_back({path, {}, ""});
        } else if (event == E::object_end || (arrays && event == E::array_end)) {
            stack.pop_back();
        } else if (event == E::key && !stack.empty()) {
            Frame& frame = stack.back();
            frame.lastKey = parsed.get<std::string>();
            if (!frame.keys.insert(frame.lastKey).second)
                twice(frame.path.empty() ? frame.lastKey : frame.path + "." + frame.lastKey);
        }
        return true;
    };
    try {
        return Json::parse(text, callback);
    } catch (const Json::parse_error& e) {
        const std::size_t pos = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        const std::size_t line = 1 + std::count(text.begin(), text.begin() + pos, '\n');
        const std::size_t lineStart = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
        const std::size_t column = pos - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
        std::string message = e.what();
        const std::size_t colon = message.find(": ");
        if (colon != std::string::npos) message = message.substr(colon + 2);
        throw InputError(file, line, std::to_string(column), "JSON syntax error: " + message);
    }
}

}  // namespace exotendon
