// The subcommands shared by `glyphscope` and the lean `glyphscope-bench` (JSON output only).
// Each takes the arguments after its name and returns the process exit code.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gs::cli {

int runQuality(const std::vector<std::string>& args, const std::string& commandLine);
int runBench(const std::vector<std::string>& args, const std::string& commandLine);
int runStability(const std::vector<std::string>& args, const std::string& commandLine);
int runMethods(const std::vector<std::string>& args);
/// What `methods --json` and `methods` print: the method table and the parameter registry.
nlohmann::json methodsJson();
std::string methodsText();
/// `chart` and `table` read JSON reports back (app/commands/images/chart_command.cpp, app/commands/table_command.cpp);
/// only the full glyphscope binary has them (chart writes PNG).
int runChart(const std::vector<std::string>& args, const std::string& commandLine);
int runTable(const std::vector<std::string>& args, const std::string& commandLine);

/// Prints "glyphscope: <message>" on one line of stderr and returns `code`.
int fail(int code, const std::string& message);
void warn(const std::string& message);

}  // namespace gs::cli
