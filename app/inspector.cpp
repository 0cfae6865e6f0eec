// The inspector window (GLFW + Dear ImGui). Built out in issue 6.
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "image_commands.h"

namespace gs::cli {

int runInspectorWindow(const std::vector<std::string>&, const std::string&) {
    return fail(kExitRuntime, "the inspector window is not in this build yet; run a subcommand (glyphscope --help).");
}

}  // namespace gs::cli
