// Checks the program makes before it computes: the output folder, the stage named when memory
// runs out.
#include "Commands.h"
#include "exotendon/io/AtomicDirectory.h"

namespace exotendon::app {

namespace {
std::string& currentStage() {
    static std::string s = "starting";
    return s;
}
}  // namespace

void setStage(const std::string& stage) { currentStage() = stage; }

const std::string& stage() { return currentStage(); }

std::string checkOutputFolder(const std::string& out, const std::string& kind,
                              const std::vector<std::string>& inputs) {
    AtomicDirectory::Spec spec;
    spec.kind = kind;
    spec.inputs = inputs;
    const std::string resolved = AtomicDirectory::check(out, spec).string();
    setStage("computing (" + kind + ")");
    return resolved;
}

}  // namespace exotendon::app
