#include "exotendon/io/StrictJson.h"

#include <algorithm>
#include <set>
#include <vector>

#include "exotendon/core/Errors.h"

namespace exotendon {

nlohmann::ordered_json parseStrictJson(const std::string& text, const std::string& file,
                                       const std::function<void(const std::string&)>& twice) {
    using Json = nlohmann::ordered_json;
    struct Frame {
        std::string path;          // of this object or array, from the root
        bool array = false;        // an array: its elements are named by index
        std::size_t elements = 0;  // an array's elements begun so far
        std::set<std::string> keys;
        std::string lastKey;  // an object's key whose value is being read
    };
    std::vector<Frame> stack;
    // The path of the value beginning now in the innermost container (an array's element is
    // counted here: a scalar element comes as a value event, a container as its start event).
    const auto childPath = [&stack]() -> std::string {
        if (stack.empty()) return "";
        Frame& parent = stack.back();
        if (parent.array) return parent.path + "[" + std::to_string(parent.elements++) + "]";
        return parent.path.empty() ? parent.lastKey : parent.path + "." + parent.lastKey;
    };
    const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        if (event == E::object_start || event == E::array_start) {
            std::string path = childPath();
            stack.push_back({std::move(path), event == E::array_start, 0, {}, ""});
        } else if (event == E::object_end || event == E::array_end) {
            stack.pop_back();
        } else if (event == E::value) {
            if (!stack.empty() && stack.back().array) ++stack.back().elements;
        } else if (event == E::key && !stack.empty()) {
            Frame& frame = stack.back();
            frame.lastKey = parsed.get<std::string>();
            if (!frame.keys.insert(frame.lastKey).second) twice(childPath());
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
