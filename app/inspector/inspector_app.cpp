#include "inspector_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "image_io.h"
#include "inspector_command.h"
#include "inspector_persist.h"
#include "panel_chart.h"
#include "panel_compare.h"
#include "panel_loupe.h"
#include "panel_method.h"
#include "panel_overlays.h"
#include "panel_screenshot.h"
#include "panel_stats.h"
#include "panel_text.h"
#include "panel_view.h"
#include "text_shaper.h"
#include "view_canvas.h"

namespace gs::inspector {

namespace {

std::string defaultFontPath() { return std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf"; }

std::vector<std::string> listFonts() {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(std::string(GS_SOURCE_DIR) + "/fonts", ec)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext == ".ttf" || ext == ".otf" || ext == ".ttc") out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string isoDate() {
    std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b;
}

}  // namespace

InspectorApp::InspectorApp(GLFWwindow* window, ui::InspectorState state, std::string commandLine)
    : window_(window), state_(std::move(state)), commandLine_(std::move(commandLine)) {
    device_ = currentDeviceInfo();
    // GS_BUILD_CACHE=0: every change rebuilds every stage (docs/cli.md), for A/B timing.
    const std::string cacheEnv = std::getenv("GS_BUILD_CACHE") ? std::getenv("GS_BUILD_CACHE") : "";
    if (!cacheEnv.empty() && cacheEnv != "0" && cacheEnv != "1")
        note("GS_BUILD_CACHE: '" + cacheEnv + "' is not 0 or 1; the build cache stays on.");
    for (auto& pv : panes_) pv.cache = cacheEnv == "0" ? nullptr : &buildCache_;
    status_.device = device_.renderer + " — " + device_.version;
    status_.timerLabel = device_.software ? "CPU time around draw + glFinish (software renderer: GPU timer queries are wrong here)"
                                          : "GPU time (GL_TIME_ELAPSED timer query)";
    status_.fonts = listFonts();
    if (state_.doc.fontPath.empty()) state_.doc.fontPath = defaultFontPath();
    // The starting font: the asked one, else the default (with the reason shown).
    auto f = loadFont(state_.doc.fontPath, state_.doc.face, outlineToleranceEm(state_.panes[0].settings.font));
    if (!f.ok()) {
        status_.fontError = f.error() + " Showing " + std::filesystem::path(defaultFontPath()).filename().string() + ".";
        std::fprintf(stderr, "glyphscope: %s\n", status_.fontError.c_str());
        state_.doc.fontPath = defaultFontPath();
        state_.doc.face = 0;
    }
}

void InspectorApp::note(const std::string& line) {
    std::fprintf(stderr, "glyphscope: %s\n", line.c_str());
    status_.message = line;
}

Result<std::shared_ptr<const Font>> InspectorApp::loadFont(const std::string& path, int face, double tol,
                                                         const std::vector<AxisValue>& variations) {
    // Each instance of a variable font is its own Font, so the renderers' caches (keyed by the
    // font) never mix two instances' glyphs.
    char key[64];
    std::snprintf(key, sizeof key, "|%d|%.9g|", face, tol);
    std::string k = path + key + formatVariations(variations);
    auto it = fonts_.find(k);
    if (it != fonts_.end()) return it->second;
    auto f = Font::load(path, face, tol, variations);
    if (!f.ok()) return makeError(f.error());
    std::shared_ptr<const Font> font = f.value();
    fonts_[k] = font;
    return font;
}

std::shared_ptr<const Font> InspectorApp::paneFont(int pane) {
    const double tol = outlineToleranceEm(state_.panes[pane].settings.font);
    auto f = loadFont(state_.doc.fontPath, state_.doc.face, tol, state_.doc.variations);
    if (f.ok()) return f.value();
    // Settings this font cannot take (a saved instance of another font): its default instance.
    auto base = loadFont(state_.doc.fontPath, state_.doc.face, tol);
    status_.fontError = f.error();
    if (base.ok() && !state_.doc.variations.empty()) {
        state_.doc.variations.clear();
        return base.value();
    }
    return nullptr;
}

const ShapingOptions& InspectorApp::shaping() {
    auto ok = validateShaping(state_.doc.shaping);
    status_.shapingError = ok.ok() ? "" : ok.error() + " Drawn with the last valid options.";
    if (ok.ok()) shaping_ = state_.doc.shaping;
    return shaping_;
}

void InspectorApp::openFont(const std::string& path) {
    std::error_code ec;
    std::string abs = std::filesystem::absolute(path, ec).string();
    if (ec) abs = path;
    auto f = loadFont(abs, 0, outlineToleranceEm(state_.panes[0].settings.font));
    if (!f.ok()) {
        // Keep drawing the last good font; say why the new one did not open.
        status_.fontError = f.error();
        note(f.error());
        return;
    }
    status_.fontError.clear();
    state_.doc.fontPath = abs;
    state_.doc.face = 0;
    state_.doc.variations.clear();  // another font's axes
}

bool InspectorApp::building() const {
    for (int i = 0; i < state_.paneCount; ++i)
        if (panes_[i].status.building) return true;
    return chartRun_ != nullptr;
}

bool InspectorApp::busy() const { return building() || !pendingFont_.empty() || fitPending_; }

PaneFrame InspectorApp::paneFrame(int i, const std::shared_ptr<const Font>& font) const {
    PaneFrame f;
    f.state = &state_;
    f.pane = i;
    f.font = font;
    f.width = std::max(1, static_cast<int>(std::lround(rects_[i].width() * fbScale_)));
    f.height = std::max(1, static_cast<int>(std::lround(rects_[i].height() * fbScale_)));
    f.transform = paneTransform(state_, f.width, f.height);
    f.maxScale = state_.view.zoom * (state_.view.world ? 4.0 : 1.0);
    f.software = device_.software;
    return f;
}

void InspectorApp::drawSidePanel(ui::UiRequests& req) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(state_.panelWidth, io.DisplaySize.y), ImGuiCond_Once);
    const float minWidth = ui::uiPx(240);  // wider on a monitor of a larger scale, as the font is
    ImGui::SetNextWindowSizeConstraints(ImVec2(minWidth, io.DisplaySize.y),
                                        ImVec2(std::max(minWidth, io.DisplaySize.x - 64), io.DisplaySize.y));
    ImGui::Begin("Glyphscope inspector", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    ui_.mark("panel");
    state_.panelWidth = ImGui::GetWindowWidth();
    if (ImGui::CollapsingHeader("Text and font", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawTextPanel(state_, status_, req, ui_);
    if (ImGui::CollapsingHeader("Method", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawMethodPanel(state_, status_, ui_);
    if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawComparePanel(state_, status_, ui_);
    if (ImGui::CollapsingHeader("View and camera", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawViewPanel(state_, req, ui_);
    if (ImGui::CollapsingHeader("Overlays", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawOverlaysPanel(state_, status_, ui_);
    if (ImGui::CollapsingHeader("Loupe", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawLoupePanel(state_, ui_);
    if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawStatsPanel(state_, status_);
    if (ImGui::CollapsingHeader("Screenshot", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawScreenshotPanel(status_, req, ui_);
    bool charts = ImGui::CollapsingHeader("Charts (quality and speed)");
    ui_.mark("chart.header");
    if (charts) ui::drawChartPanel(state_, status_, req, ui_);
    if (!status_.message.empty()) ImGui::TextWrapped("%s", status_.message.c_str());
    ImGui::End();
}

void InspectorApp::handleRequests(const ui::UiRequests& req) {
    if (!req.openFont.empty()) openFont(req.openFont);
    if (!pendingFont_.empty()) {
        openFont(pendingFont_);
        pendingFont_.clear();
    }
    if (req.resetView) {
        ui::ViewState fresh;
        fresh.world = state_.view.world;
        state_.view = fresh;
        ui_.zoomTarget = 0;
    }
    if (req.fitView) fitPending_ = true;
    if (req.copyCommand) {
        glfwSetClipboardString(window_, status_.command.c_str());
        note("copied: " + status_.command);
    }
    if (req.startChart) startChart();
    if (req.cancelChart && chartRun_) {
        chartRun_.reset();
        status_.chart.running = false;
        status_.chart.error = "cancelled";
    }
    if (req.saveChart) saveChart();
    if (req.exportPane) {
        auto r = exportActivePane(shotsDir_);
        if (r.ok()) status_.lastExport = r.value();
        else note(r.error());
    }
    if (req.screenshot) {
        auto r = saveViewScreenshot(shotsDir_);
        if (r.ok()) {
            status_.lastScreenshot = r.value();
            note("saved " + r.value());
        } else {
            note(r.error());
        }
    }
}

void InspectorApp::updatePanes() {
    for (int i = 0; i < state_.paneCount; ++i) {
        PaneView& pv = panes_[i];
        const ui::PaneState& want = state_.panes[i];
        std::shared_ptr<const Font> font = paneFont(i);
        if (!font) continue;
        pv.update(want, font, state_.doc.text, state_.doc.sizePx, shaping());
        pv.render(paneFrame(i, font));
    }
    for (int i = state_.paneCount; i < ui::kMaxPanes; ++i) panes_[i].cancelBuild();
    // The loupe: the pinned pixel, or the one under the cursor.
    status_.loupe = ui::LoupeData{};
}

void InspectorApp::fitView() {
    const cli::TextScene* ts = panes_[state_.activePane].textScene();
    if (!ts) return;  // not laid out yet: try again next frame
    fitPending_ = false;
    const Box& ink = ts->layout.inkPx;
    if (ink.empty()) return;
    double w = rects_[0].width() * fbScale_, h = rects_[0].height() * fbScale_;
    Vec2 size = ink.size(), centre = 0.5 * (ink.lo + ink.hi);
    // Under the camera the near side grows: leave more room.
    double room = state_.view.world ? 0.6 : 1.0;
    double zoom = room * std::min(0.85 * w / std::max(1e-6, size.x), 0.8 * h / std::max(1e-6, size.y));
    zoom = std::clamp(zoom, ui::minZoom(state_), ui::maxZoom(state_));
    state_.view.zoom = zoom;
    state_.view.panX = w / 2 - zoom * centre.x;
    state_.view.panY = h / 2 - zoom * centre.y;
    ui_.zoomTarget = 0;
}

void InspectorApp::refreshStatus() {
    status_.fontName = std::filesystem::path(state_.doc.fontPath).filename().string();
    for (int i = 0; i < ui::kMaxPanes; ++i) {
        status_.panes[i] = panes_[i].status;
        if (status_.panes[i].label.empty())
            status_.panes[i].label = methodLabel(state_.panes[i].method, state_.panes[i].settings);
    }
    status_.missing.clear();
    if (const cli::TextScene* ts = panes_[state_.activePane].textScene())
        for (char32_t c : ts->layout.missing) status_.missing.push_back(encodeUtf8(c));
    int a = state_.activePane;
    std::shared_ptr<const Font> font = paneFont(a);
    status_.axes.clear();
    status_.instances.clear();
    status_.coords.clear();
    status_.unusedFeatures.clear();
    if (font) {
        status_.axes = font->axes();
        status_.instances = font->namedInstances();
        status_.coords = font->designCoords();
        status_.unusedFeatures = featuresMissingFrom(*font, shaping().features);
    }
    if (font)
        status_.command = renderCommand(state_, a, *font, panes_[a].status.width, panes_[a].status.height,
                                        panes_[a].status.available);
}

void InspectorApp::frame() {
    ++frames_;
    ImGuiIO& io = ImGui::GetIO();
    fbScale_ = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1.0f;
    rects_ = ui::paneRects(state_, io.DisplaySize.x, io.DisplaySize.y);
    ui::UiRequests req;
    drawSidePanel(req);
    rects_ = ui::paneRects(state_, io.DisplaySize.x, io.DisplaySize.y);
    ui::ViewPointer ptr = ui::drawViewCanvas(state_, status_, rects_, fbScale_, ui_);
    if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) req.screenshot = true;
        if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) req.resetView = true;
        if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) req.fitView = true;
    }
    ui::drawChartWindow(state_, status_, req, ui_);
    handleRequests(req);
    updatePanes();
    stepChart();
    if (fitPending_) fitView();
    // The loupe samples after the panes drew this frame.
    if (state_.loupe.enabled) {
        int pane = state_.loupe.pinned ? state_.activePane : ptr.pane;
        int cx = state_.loupe.pinned ? state_.loupe.pinX : static_cast<int>(std::floor(ptr.x));
        int cy = state_.loupe.pinned ? state_.loupe.pinY : static_cast<int>(std::floor(ptr.y));
        if (pane >= 0 && pane < state_.paneCount) {
            std::shared_ptr<const Font> font = paneFont(pane);
            if (font) {
                status_.loupe = panes_[pane].sampleLoupe(paneFrame(pane, font), cx, cy, state_.loupe.radius);
                status_.loupe.pane = pane;
            }
        }
    }
    refreshStatus();
    ui_.building = building();
    ui::drawLoupeWindow(state_, status_, ui_);
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    if (w > 0 && h > 0) state_.windowW = w, state_.windowH = h;
}

void InspectorApp::present(int fbW, int fbH) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbW, fbH);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.16f, 0.16f, 0.18f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < state_.paneCount; ++i)
        panes_[i].target.blitToWindow(static_cast<int>(std::lround(rects_[i].x0 * fbScale_)),
                                      static_cast<int>(std::lround(rects_[i].y0 * fbScale_)), fbH);
}

nlohmann::json InspectorApp::screenshotJson(const std::string& image) const {
    nlohmann::json j = stateToJson(state_);
    j["kind"] = "inspector-screenshot";
    j["image"] = image;
    j["tool_version"] = GLYPHSCOPE_VERSION;
    j["date"] = isoDate();
    j["command"] = commandLine_;
    j["device"] = {{"vendor", device_.vendor}, {"renderer", device_.renderer}, {"version", device_.version}};
    j["timer"] = device_.software ? "cpu-finish" : "gl-timer-query";
    j["font_error"] = status_.fontError;
    j["shaping_error"] = status_.shapingError;
    nlohmann::json axes = nlohmann::json::array(), instances = nlohmann::json::array();
    for (std::size_t i = 0; i < status_.axes.size(); ++i) {
        const VariationAxis& a = status_.axes[i];
        axes.push_back({{"tag", a.tag}, {"name", a.name}, {"min", a.minValue}, {"default", a.defaultValue},
                        {"max", a.maxValue}, {"value", i < status_.coords.size() ? status_.coords[i] : a.defaultValue}});
    }
    for (const auto& inst : status_.instances) instances.push_back({{"name", inst.name}, {"coords", inst.coords}});
    j["font_axes"] = axes;
    j["font_instances"] = instances;
    j["render_command"] = status_.command;
    j["message"] = status_.message;
    j["last_screenshot"] = status_.lastScreenshot;
    j["last_export"] = status_.lastExport;
    j["panes_status"] = nlohmann::json::array();
    for (int i = 0; i < state_.paneCount; ++i) {
        const ui::PaneStatus& p = panes_[i].status;
        std::string cmd;
        auto f = const_cast<InspectorApp*>(this)->paneFont(i);
        if (f) cmd = renderCommand(state_, i, *f, p.width, p.height, p.available);
        j["panes_status"].push_back(
            {{"method", state_.panes[i].method},
             {"built_method", p.builtMethod},
             {"label", p.label},
             {"builds", p.builds},
             {"building", p.building},
             {"build_stage", p.buildStage},
             {"build_frames", p.buildFrames},
             {"error", p.error},
             {"rect", {{"x", std::lround(rects_[i].x0 * fbScale_)}, {"y", std::lround(rects_[i].y0 * fbScale_)},
                       {"width", p.width}, {"height", p.height}}},
             {"render_command", cmd},
             {"glyph_count", p.stats.glyphCount},
             {"build_ms", p.stats.buildMs},
             {"rebuild_ms", p.rebuildMs},
             {"gpu_bytes", p.stats.gpuBytes},
             {"draw_ms", p.drawMs},
             {"error_rmse", p.errorRmse},
             {"change_ms", p.changeMs},
             {"stages", [&] {
                  nlohmann::json a = nlohmann::json::array();
                  for (const auto& st : p.stats.stages)
                      a.push_back({{"name", st.name}, {"built", st.built}, {"reused", st.reused}, {"ms", st.ms}});
                  return a;
              }()},
             {"curves", p.curves.quadratics},
             {"cubics", p.curves.cubics},
             {"cubic_error_em", p.curves.errorEm},
             {"cubic_error_glyph", p.worstCurveGlyph},
             {"supports", [&] {
                  nlohmann::json a = nlohmann::json::array();
                  for (const auto& o : overlayCatalogue())
                      if (o.kind == OverlayKind::DebugView && p.available[static_cast<std::size_t>(o.id)])
                          a.push_back(o.name);
                  return a;
              }()}});
    }
    const ui::LoupeData& l = status_.loupe;
    if (l.valid) {
        int n = 2 * l.radius + 1;
        const ui::LoupePixel& c = l.pixels[static_cast<std::size_t>(l.radius) * n + l.radius];
        j["loupe_sample"] = {{"pane", l.pane},           {"x", l.centreX},           {"y", l.centreY},
                             {"rendered", c.rendered},   {"reference", c.reference}, {"method_value", l.methodValue},
                             {"glyph", l.glyphInfo}};
    }
    j["panel"] = {{"width", std::lround(state_.panelWidth * fbScale_)}};
    const ui::ChartStatus& c = status_.chart;
    j["chart"] = {{"running", c.running}, {"steps_done", c.stepsDone}, {"step_count", c.stepCount},
                  {"error", c.error},     {"width", c.width},          {"height", c.height},
                  {"quality_results", chartQuality_.is_object() ? chartQuality_["results"].size() : 0},
                  {"bench_results", chartBench_.is_object() ? chartBench_["results"].size() : 0},
                  {"saved", c.savedTo}};
    if (auto it = ui_.items.find("chart.image"); it != ui_.items.end() && state_.chart.open && c.textureId)
        j["chart"]["rect"] = {{"x", std::lround(it->second[0] * fbScale_)}, {"y", std::lround(it->second[1] * fbScale_)},
                              {"width", std::lround((it->second[2] - it->second[0]) * fbScale_)},
                              {"height", std::lround((it->second[3] - it->second[1]) * fbScale_)}};
    j["frame"] = frames_;
    return j;
}

Result<std::string> InspectorApp::saveViewScreenshot(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    int x0 = static_cast<int>(std::lround(rects_[0].x0 * fbScale_)), y0 = 0;
    int W = 0, H = 0;
    for (int i = 0; i < state_.paneCount; ++i) {
        W = std::max(W, static_cast<int>(std::lround(rects_[i].x0 * fbScale_)) - x0 + panes_[i].target.width());
        H = std::max(H, static_cast<int>(std::lround(rects_[i].y0 * fbScale_)) - y0 + panes_[i].target.height());
    }
    std::vector<uint8_t> rgb(static_cast<std::size_t>(W) * H * 3, 41);
    for (int i = 0; i < state_.paneCount; ++i) {
        const ViewTarget& t = panes_[i].target;
        std::vector<uint8_t> px = t.read(0, 0, t.width(), t.height());
        int ox = static_cast<int>(std::lround(rects_[i].x0 * fbScale_)) - x0;
        int oy = static_cast<int>(std::lround(rects_[i].y0 * fbScale_)) - y0;
        for (int y = 0; y < t.height(); ++y)
            for (int x = 0; x < t.width(); ++x)
                for (int k = 0; k < 3; ++k)
                    rgb[(static_cast<std::size_t>(oy + y) * W + ox + x) * 3 + k] =
                        px[(static_cast<std::size_t>(y) * t.width() + x) * 4 + k];
    }
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::string what = state_.paneCount == 1 ? state_.panes[0].method : "compare" + std::to_string(state_.paneCount);
    std::string base = dir + "/inspector-" + what + "-" + stamp;
    for (int n = 2; std::filesystem::exists(base + ".png"); ++n)
        base = dir + "/inspector-" + what + "-" + stamp + "-" + std::to_string(n);
    auto w = writePng(base + ".png", W, H, 3, rgb);
    if (!w.ok()) return makeError(w.error());
    std::ofstream(base + ".json") << screenshotJson("view").dump(2) << "\n";
    return base + ".png";
}

Result<void> InspectorApp::saveWindowScreenshot(const std::string& path, int fbW, int fbH) {
    std::vector<uint8_t> px(static_cast<std::size_t>(fbW) * fbH * 3), rgb(px.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, fbW, fbH, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    for (int y = 0; y < fbH; ++y)
        std::copy_n(&px[static_cast<std::size_t>(fbH - 1 - y) * fbW * 3], fbW * 3, &rgb[static_cast<std::size_t>(y) * fbW * 3]);
    auto w = writePng(path, fbW, fbH, 3, rgb);
    if (!w.ok()) return makeError(w.error());
    std::ofstream(path + ".json") << screenshotJson("window").dump(2) << "\n";
    return {};
}

}  // namespace gs::inspector
