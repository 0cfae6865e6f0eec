// The inspector window: GLFW 3.3 + Dear ImGui 1.86 on OpenGL 4.5 core. Parses the options,
// restores the saved state, runs the frame loop (optionally driven by a --ui-script) and
// saves the state and the window layout on exit. Panels live in ui/, the rest in inspector_app.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "image_commands.h"
#include "inspector_app.h"
#include "inspector_options.h"
#include "inspector_persist.h"
#include "inspector_script.h"

namespace gs::cli {

namespace {

void onGlfwError(int code, const char* text) { std::fprintf(stderr, "glyphscope: GLFW error %d: %s\n", code, text); }

void onDrop(GLFWwindow* w, int count, const char** paths) {
    auto* app = static_cast<inspector::InspectorApp*>(glfwGetWindowUserPointer(w));
    if (app && count > 0) app->dropFile(paths[0]);
}

// ImGui's built-in font (ProggyClean) has Latin-1 only, and our labels, ranges and messages also
// use dashes, θ, ≤ and the like, which it would draw as '?'. Those few glyphs are merged in from
// the bundled Open Sans at the same pixel size, so every layout keeps the built-in font's metrics.
// Without the file the built-in font stays as it is.
void addUiFonts(ImGuiIO& io) {
    io.Fonts->AddFontDefault();
    static std::vector<char> data;  // the atlas reads it until it is built; kept for the process
    std::ifstream in(std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf", std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (data.empty()) return;
    static const ImWchar ranges[] = {0x0391, 0x03C9,  // Greek (θ, π, Δ)
                                     0x2010, 0x2027,  // dashes, quotes, bullet, ellipsis
                                     0x2190, 0x21FF,  // arrows
                                     0x2200, 0x22FF,  // mathematical operators (≤, ≥, −, √, ≈)
                                     0};
    ImFontConfig cfg;
    cfg.MergeMode = true;
    cfg.FontDataOwnedByAtlas = false;
    cfg.PixelSnapH = true;
    io.Fonts->AddFontFromMemoryTTF(data.data(), static_cast<int>(data.size()), 13.0f, &cfg, ranges);
}

}  // namespace

int runInspectorWindow(const std::vector<std::string>& argv, const std::string& commandLine) {
    using namespace gs::inspector;
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::fputs(inspectorHelp(), stdout);
            return kExitOk;
        }
    auto args = parseInspectorArgs(argv);
    if (!args.ok()) return fail(kExitUsage, args.error());
    ui::InspectorState state;
    RunOptions run;
    run.reset = args.value().flags.count("--reset") > 0;
    std::string loadNote;
    if (!run.reset) loadState(state, loadNote);
    auto applied = applyInspectorArgs(args.value(), state, run);
    if (!applied.ok()) return fail(kExitUsage, applied.error());
    if (args.value().has("--variations")) {
        // An axis the font lacks or a value past its range is a usage error, as for the commands.
        std::string path = state.doc.fontPath.empty() ? std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf"
                                                      : state.doc.fontPath;
        auto font = Font::load(path, state.doc.face);
        if (!font.ok()) return fail(kExitRuntime, font.error());
        auto ok = checkVariations(*font.value(), state.doc.variations);
        if (!ok.ok()) return fail(kExitUsage, ok.error());
    }
    std::optional<UiScript> script;
    if (!run.script.empty()) {
        auto s = UiScript::parse(run.script);
        if (!s.ok()) return fail(kExitUsage, s.error());
        script = std::move(s.value());
    }

    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return fail(kExitRuntime, "GLFW could not start (is DISPLAY an X server?).");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(state.windowW, state.windowH, "Glyphscope inspector", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return fail(kExitRuntime, "could not open an OpenGL 4.5 core window (GLFW said why above).");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(run.screenshot.empty() && !script ? 1 : 0);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    std::string dir = configDir();
    std::string ini = dir.empty() || run.noSave ? "" : dir + "/imgui.ini";
    io.IniFilename = ini.empty() ? nullptr : ini.c_str();
    addUiFonts(io);
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0;
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    int exitCode = kExitOk;
    {
        InspectorApp app(window, state, commandLine);
        glfwSetWindowUserPointer(window, &app);
        glfwSetDropCallback(window, onDrop);
        if (!loadNote.empty()) app.note(loadNote);
        if (run.fit) app.requestFit();
        if (!run.shotsDir.empty()) app.setShotsDir(run.shotsDir);
        int frame = 0, settledFrames = 0;
        const int maxFrames = run.frames + 2000;
        while (!glfwWindowShouldClose(window)) {
            glfwPollEvents();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            if (script) script->apply(io, app.ui(), app.viewX(), app.viewY());
            ImGui::NewFrame();
            app.frame();
            ImGui::Render();
            int fbW = 0, fbH = 0;
            glfwGetFramebufferSize(window, &fbW, &fbH);
            app.present(fbW, fbH);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            ++frame;
            if (script) {
                std::string shot = script->takeShot();
                if (!shot.empty()) {
                    auto r = app.saveWindowScreenshot(shot, fbW, fbH);
                    if (!r.ok()) app.note(r.error()), exitCode = kExitRuntime;
                }
            }
            bool settled = !app.busy() && (!script || script->done());
            settledFrames = settled ? settledFrames + 1 : 0;
            // Exit once N frames ran and the last two were settled (builds done, script played).
            if (!run.screenshot.empty() && ((frame >= run.frames && settledFrames >= 2) || frame >= maxFrames)) {
                if (frame >= maxFrames) app.note("--screenshot: still busy after " + std::to_string(frame) + " frames; saving anyway.");
                auto r = app.saveWindowScreenshot(run.screenshot, fbW, fbH);
                if (!r.ok()) {
                    std::fprintf(stderr, "glyphscope: %s\n", r.error().c_str());
                    exitCode = kExitRuntime;
                }
                break;
            }
            glfwSwapBuffers(window);
        }
        if (script && !script->error().empty()) exitCode = kExitRuntime;
        std::string why;
        if (!run.noSave && !saveState(app.state(), why)) std::fprintf(stderr, "glyphscope: %s\n", why.c_str());
        if (!run.noSave && io.IniFilename) ImGui::SaveIniSettingsToDisk(io.IniFilename);
        glfwSetWindowUserPointer(window, nullptr);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}

}  // namespace gs::cli
