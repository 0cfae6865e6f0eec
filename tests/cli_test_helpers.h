// Running the built executables from a test (glyphscope, glyphscope-bench, gs_export_loader):
// shell lines and their exit codes, what they printed, the files they wrote, and a folder of
// its own for a test. The tests say what the output must be; nothing here checks it.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gs::test {

/// A built executable: GS_BINARY_DIR/`name`.
inline std::string binaryPath(const std::string& name) { return std::string(GS_BINARY_DIR) + "/" + name; }

/// The exit code in a std::system status; 128 + the signal's number where a signal ended the
/// process (a crash), -1 where the shell could not run it.
inline int exitCode(int status) {
    if (status == -1) return -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

/// Runs a shell line; its exit code.
inline int runLine(const std::string& line) { return exitCode(std::system(line.c_str())); }

/// Runs shell lines at once (starting a binary is mostly loading its shared libraries); their
/// exit codes, in the lines' order.
inline std::vector<int> runAll(const std::vector<std::string>& lines) {
    std::vector<std::future<int>> jobs;
    for (const auto& l : lines) jobs.push_back(std::async(std::launch::async, [l] { return runLine(l); }));
    std::vector<int> codes;
    for (auto& j : jobs) codes.push_back(j.get());
    return codes;
}

/// The whole file, bytes as they are ("" where it cannot be read).
inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The file's JSON: null where the file is missing, a discarded value where it is no JSON.
inline nlohmann::json loadJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) return nlohmann::json();
    return nlohmann::json::parse(in, nullptr, false);
}

/// How many lines `s` ends ('\n's): a one-line error is 1.
inline int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// `s` quoted for sh.
inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// `name` in this process's scratch folder (made on first use; one a process, since ctest runs
/// tests as parallel processes; kept after the run).
inline std::string scratchPath(const std::string& name) {
    static const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("glyphscope-tests-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

struct CommandResult {
    int code = -1;  // exitCode()'s
    std::string out, err;
};

/// Runs `env` GS_BINARY_DIR/`binary` `args` through the shell (`args` as sh reads them), its
/// stdout and stderr kept in scratch files of their own.
inline CommandResult runBinary(const std::string& binary, const std::string& args, const std::string& env = "") {
    static std::atomic<int> counter{0};
    const std::string n = std::to_string(counter++);
    const std::string out = scratchPath("stdout-" + n + ".txt"), err = scratchPath("stderr-" + n + ".txt");
    int code = runLine(env + " " + binaryPath(binary) + " " + args + " >" + out + " 2>" + err);
    return {code, readFile(out), readFile(err)};
}

/// A test that runs the glyphscope binary in a folder of its own (`prefix`, the process and the
/// test's name, under the temp folder), removed after a test that passed. It skips where the
/// build has no glyphscope (GLYPHSCOPE_INSPECTOR=OFF).
class GlyphscopeFolderTest : public ::testing::Test {
protected:
    explicit GlyphscopeFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}
    void SetUp() override {
        if (!std::filesystem::exists(binaryPath("glyphscope")))
            GTEST_SKIP() << "this build has no glyphscope binary (GLYPHSCOPE_INSPECTOR=OFF).";
        dir_ = std::filesystem::temp_directory_path() /
               (prefix_ + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure() && !dir_.empty()) std::filesystem::remove_all(dir_);
    }
    /// `name` in the test's folder.
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;

private:
    std::string prefix_;
};

}  // namespace gs::test
