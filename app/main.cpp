// glyphscope: the inspector when run without a subcommand, and every subcommand (headless).
#include <cstdio>
#include <cstring>

#include "cli_args.h"
#include "commands.h"
#include "image_commands.h"

namespace {

const char* kHelp = R"(glyphscope — inspect and measure GPU font rendering methods

  glyphscope                               the inspector (a window; headless: writes the compare screenshot)
  glyphscope render    --font F --method M [--size PX] [--text S] [--width W --height H]
                       [--origin X,Y] [--face N] [--set key=value]... [--rotate DEG]
                       [--camera YAW,PITCH,DIST] [--fg RGB --bg RGB]
                       [--overlay regions,error,bands,cost,points] --out OUT.png
  glyphscope reference --font F [--size PX] [--text S] [--width W --height H] [--origin X,Y]
                       [--samples exact|N] --out OUT.png
  glyphscope compare   --font F [--methods LIST|all] [--text S] [--size PX] --out OUT.png
  glyphscope quality   --font F [--methods LIST|all] [--sizes 12,24,48,96,192]
                       [--glyphs ascii|caps|STRING] [--set key=value]... --json OUT.json
  glyphscope bench     --font F [--methods LIST|all] [--sizes ...] [--frames N] [--warmup N]
                       [--repeats R] [--set key=value]... --json OUT.json
  glyphscope stability --font F [--methods LIST|all] [--sizes 12,24,48,96,192] [--set key=value]...
                       [--tests shimmer,rotation,tilt,scale,magnify,torture] [--quick]
                       [--target rgba32f|rgba8] [--magnify-em PX] --json OUT.json
  glyphscope export    --font F --method M [--face N] [--set key=value]... [--size PX]
                       [--charset ascii|latin1|FILE|STRING | --text S] [--variations ...] --out DIR
                       (or --manifest DIR/manifest.json [--font F] --out DIR2)
                                                   a method's textures, layout, shaders and manifest for an engine
  glyphscope chart     IN.json... --out OUT.png    one font's bench (+ quality, stability): time vs error
  glyphscope table     IN.json... [--format md|csv] [--tables perf,ratio,rmse,stability]
                       [--thesis PATH] [--out FILE]  the thesis-style tables, ours beside the thesis's
  glyphscope methods   [--json]                      the methods and the parameter registry
  glyphscope --help | --version

Text (render, reference, compare, bench, stability, export --text and the inspector; quality and
export take --variations):
  --features "kern=0,liga=0,smcp"   OpenType features, HarfBuzz's syntax (default: the font's)
  --script Arab                     ISO 15924 script of every run (default: detected per run)
  --language ar                     BCP 47 language (default: none)
  --direction auto|ltr|rtl          auto: bidirectional runs in visual order (FriBidi); ltr/rtl:
                                    the whole text shaped in that direction
  --variations wght=700,wdth=80     a variable font's instance (axes: the inspector lists them)

Exit codes: 0 success, 1 runtime error (bad font, no GL context, GPU failure), 2 usage error.
)";

}  // namespace

int main(int argc, char** argv) {
    using namespace gs::cli;
    std::string line = joinArgv(argc, argv);
    if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
        std::printf("glyphscope %s\n", GLYPHSCOPE_VERSION);
        return kExitOk;
    }
    if (argc < 2 || argv[1][0] == '-') return runInspector(std::vector<std::string>(argv + 1, argv + argc), line);
    std::vector<std::string> rest(argv + 2, argv + argc);
    std::string cmd = argv[1];
    if (cmd == "render") return runRender(rest, line);
    if (cmd == "reference") return runReference(rest, line);
    if (cmd == "compare") return runCompare(rest, line);
    if (cmd == "quality") return runQuality(rest, line);
    if (cmd == "bench") return runBench(rest, line);
    if (cmd == "stability") return runStability(rest, line);
    if (cmd == "methods") return runMethods(rest);
    if (cmd == "export") return runExport(rest, line);
    if (cmd == "chart") return runChart(rest, line);
    if (cmd == "table") return runTable(rest, line);
    return fail(kExitUsage, "unknown command '" + cmd + "' (see glyphscope --help).");
}
