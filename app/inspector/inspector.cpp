// The inspector window: GLFW 3.3 + Dear ImGui 1.86 on OpenGL 4.5 core. Parses the options,
// restores the saved state, runs the frame loop (optionally driven by a --ui-script) and
// saves the state and the window layout on exit. Panels live in ui/, the rest in inspector_app.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "image_commands.h"
#include "inspector_app.h"
#include "inspector_options.h"
#include "inspector_persist.h"
#include "inspector_script.h"
#include "ui_context.h"

namespace gs::cli {

namespace {

void onGlfwError(int code, const char* text) { std::fprintf(stderr, "glyphscope: GLFW error %d: %s\n", code, text); }

void onDrop(GLFWwindow* w, int count, const char** paths) {
    auto* app = static_cast<inspector::InspectorApp*>(glfwGetWindowUserPointer(w));
    if (app && count > 0) app->dropFile(paths[0]);
}

// [SECTION] UI font
// The UI text is the bundled Open Sans, a readable proportional face, at kUiFontPx times the
// window's content scale (the monitor's scale setting, glfwGetWindowContentScale), with the
// arrows and maths signs Open Sans lacks merged in from the bundled Linux Libertine. Without
// Open Sans, ImGui's built-in bitmap font (ProggyClean, Latin-1 only) at 13 px times the scale.

const std::vector<char>& bundledFont(const std::string& file) {
    static std::map<std::string, std::vector<char>> bytes;  // the atlas reads them on every rebuild
    auto it = bytes.find(file);
    if (it != bytes.end()) return it->second;
    std::ifstream in(std::string(GS_SOURCE_DIR) + "/fonts/" + file, std::ios::binary);
    return bytes[file] = std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

float contentScale(GLFWwindow* window) {
    float x = 1, y = 1;
    glfwGetWindowContentScale(window, &x, &y);
    return std::clamp(std::max(x, y), 1.0f, 4.0f);
}

/// Rebuilds the font atlas's inputs for `scale`; the caller (re)makes the texture.
void loadUiFonts(ImGuiIO& io, float scale) {
    io.Fonts->Clear();
    const std::vector<char>& sans = bundledFont("OpenSans-Regular.ttf");
    if (sans.empty()) {
        ImFontConfig cfg;
        cfg.SizePixels = 13.0f * scale;
        io.Fonts->AddFontDefault(&cfg);
        return;
    }
    static const ImWchar sansRanges[] = {0x0020, 0x017F,  // Latin-1, Latin Extended-A
                                         0x0370, 0x03FF,  // Greek (θ, π, Δ)
                                         0x2000, 0x209F,  // dashes, quotes, bullet, ellipsis, super/subscripts
                                         0x2200, 0x22FF,  // those of ≤, ≥, −, √, ≈ it has
                                         0};
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;
    io.Fonts->AddFontFromMemoryTTF(const_cast<char*>(sans.data()), static_cast<int>(sans.size()), ui::kUiFontPx * scale,
                                   &cfg, sansRanges);
    const std::vector<char>& serif = bundledFont("LinLibertine_R.otf");
    if (serif.empty()) return;
    // Merged glyphs never replace one already in the font, so these only fill Open Sans's gaps.
    static const ImWchar extraRanges[] = {0x2190, 0x21FF,  // arrows
                                          0x2200, 0x22FF,  // mathematical operators
                                          0};
    ImFontConfig merge;
    merge.MergeMode = true;
    merge.FontDataOwnedByAtlas = false;
    io.Fonts->AddFontFromMemoryTTF(const_cast<char*>(serif.data()), static_cast<int>(serif.size()),
                                   ui::kUiFontPx * scale, &merge, extraRanges);
}

/// The fonts and the style's sizes at `scale`, from the unscaled style `base`.
void applyUiScale(ImGuiIO& io, const ImGuiStyle& base, float scale, bool backendReady) {
    loadUiFonts(io, scale);
    if (backendReady) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    ImGui::GetStyle() = base;
    ImGui::GetStyle().ScaleAllSizes(scale);
}

}  // namespace

int runInspectorWindow(const std::vector<std::string>& argv, const std::string& commandLine) {
    using namespace gs::inspector;
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::fputs(inspectorHelp().c_str(), stdout);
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
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0;
    const ImGuiStyle baseStyle = ImGui::GetStyle();
    float uiScale = contentScale(window);
    applyUiScale(io, baseStyle, uiScale, false);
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
            // Moved to a monitor of another scale: fonts and sizes follow.
            if (float scale = contentScale(window); scale != uiScale) applyUiScale(io, baseStyle, uiScale = scale, true);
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
