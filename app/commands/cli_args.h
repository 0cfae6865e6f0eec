// Command-line parsing for the subcommands: `--name value` options, repeatable `--set`,
// and the error contract of docs/cli.md (one line on stderr, exit 2 for usage errors).
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "font_loader.h"
#include "result.h"
#include "method_table.h"
#include "settings.h"

namespace gs::cli {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitUsage = 2;

/// Parsed options of one subcommand.
struct Args {
    std::map<std::string, std::string> values;  // last value of each option
    std::vector<std::string> sets;              // every --set, in order
    std::vector<std::string> positional;
    std::set<std::string> flags;
    bool has(const std::string& k) const { return values.count(k) > 0; }
    std::string get(const std::string& k, const std::string& def = "") const {
        auto it = values.find(k);
        return it == values.end() ? def : it->second;
    }
};

/// `valued` lists options that take a value, `flags` those that do not; anything else is an error.
Result<Args> parseArgs(const std::vector<std::string>& argv, const std::set<std::string>& valued,
                       const std::set<std::string>& flags = {});

// Numbers: parseNumber and parseInteger of settings.h, shared with the parameter registry.
Result<std::vector<double>> parseNumberList(const std::string& option, const std::string& text, double lo, double hi);
/// "X,Y" pairs and triples.
Result<std::vector<double>> parseTuple(const std::string& option, const std::string& text, std::size_t n);
/// "RGB" as hex rrggbb (or #rrggbb) or r,g,b in 0–255; result in 0–1.
Result<std::vector<double>> parseColour(const std::string& option, const std::string& text);

/// "all" or a comma list of method ids, each checked; errors name `option`, the option typed.
Result<std::vector<std::string>> parseMethods(const std::string& text, const std::string& option = "--methods");
/// One method id (not "all"), checked; errors name `option`.
Result<std::string> parseMethod(const std::string& text, const std::string& option = "--method");

/// One settings variant of a method after expanding `--set key=v1,v2` sweeps.
struct Variant {
    std::string method;
    Settings settings;
    std::vector<std::pair<std::string, std::string>> swept;  // key → value of this combination
};
/// Applies the --set list to every method: a key no requested method uses is an error;
/// swept keys multiply variants of the methods that use them.
Result<std::vector<Variant>> expandVariants(const std::vector<std::string>& methods, const std::vector<std::string>& sets);

/// For method `method` (a no-op for all but atlas): whether its bitmaps of `glyphs` at `sizePx`
/// fit the current context's GL_MAX_TEXTURE_SIZE. The atlas rasterizes every glyph before it can
/// check the limit (at 100,000 px per em one glyph is 80 GB of doubles), so the commands ask first.
Result<void> checkAtlasLimit(const std::string& method, const Settings& settings, const Font& font,
                             const std::vector<uint32_t>& glyphs, double sizePx);

std::string joinArgv(int argc, char** argv);
std::vector<std::string> splitList(const std::string& text, char sep = ',');

}  // namespace gs::cli
