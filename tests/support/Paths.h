#pragma once
// Paths of the shared raw data (beside the checkout) and of the project's own files.
#include <string>

namespace exotendon::test {

inline std::string sharedRaw(const std::string& relative) {
    return std::string(EXOTENDON_SHARED_DIR) + "/data/raw/" + relative;
}
inline std::string sourceFile(const std::string& relative) {
    return std::string(EXOTENDON_SOURCE_DIR) + "/" + relative;
}
inline const std::string kRajagopal = "osim-core-example3DWalking/";
inline const std::string kSubject01 = "osim-models-gait10dof18musc/";

}  // namespace exotendon::test
