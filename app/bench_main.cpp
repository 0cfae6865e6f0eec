// glyphscope-bench: the lean, copyable build of `quality`, `bench`, `stability` and `methods`
// (core, its GL layer, EGL, libepoxy and FreeType only; JSON out, no image files, no window).
#include <cstdio>
#include <cstring>

#include "cli_args.h"
#include "commands.h"

int main(int argc, char** argv) {
    using namespace gs::cli;
    std::string line = joinArgv(argc, argv);
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::printf("usage: glyphscope-bench quality|bench|stability|methods [options]  (see glyphscope --help)\n");
        return argc < 2 ? kExitUsage : kExitOk;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::printf("glyphscope-bench %s\n", GLYPHSCOPE_VERSION);
        return kExitOk;
    }
    std::vector<std::string> rest(argv + 2, argv + argc);
    std::string cmd = argv[1];
    if (cmd == "quality") return runQuality(rest, line);
    if (cmd == "bench") return runBench(rest, line);
    if (cmd == "stability") return runStability(rest, line);
    if (cmd == "methods") return runMethods(rest);
    return fail(kExitUsage, "unknown command '" + cmd + "' (quality, bench, stability, methods).");
}
