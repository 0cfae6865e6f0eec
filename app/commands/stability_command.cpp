// `stability`: where each method fails (DESIGN.md): shimmer, rotation, tilt, scale, corner
// magnification and torture outlines, each against the exact reference of the same transform.
#include "cli_args.h"
#include "commands.h"

namespace gs::cli {

int runStability(const std::vector<std::string>&, const std::string&) {
    return fail(kExitRuntime, "stability: not built yet in this version.");
}

}  // namespace gs::cli
