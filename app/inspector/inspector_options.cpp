#include "inspector_options.h"

#include <cmath>
#include <filesystem>

#include "text_scene.h"

namespace gs::inspector {

namespace {

const std::set<std::string> kValued = {"--font",   "--face",   "--method", "--compare", "--set",       "--text",
                                       "--size",   "--fg",     "--bg",     "--camera",  "--rotate",    "--overlay",
                                       "--zoom",   "--pan",    "--window", "--screenshot", "--frames", "--ui-script",
                                       "--loupe",  "--panel-width", "--shots-dir", "--features", "--script",
                                       "--language", "--direction", "--variations"};
const std::set<std::string> kFlags = {"--reset", "--no-save", "--fit"};

}  // namespace

std::string inspectorHelp() {
    std::string help = R"(glyphscope [options]   the inspector (a window; without a display: the headless comparison)
  --font F --face N --text S --size PX --fg RGB --bg RGB
  --features LIST --script TAG --language TAG --direction auto|ltr|rtl --variations wght=700,...
  --method M | --compare M1,M2[,M3,M4]       one pane, or 2 or 4 panes with a locked camera
  --set [PANE:]key=value ...                 a parameter (every pane, or pane 1-4)
  --zoom Z --pan X,Y | --fit --rotate DEG | --camera YAW,PITCH,DIST
  --overlay LIST                             of: %OVERLAYS%
  --loupe X,Y                                show the loupe pinned at pane-1 pixel X,Y
  --window WxH --panel-width PX
  --screenshot FILE [--frames N]             save the window as PNG (+ FILE.json) and exit
  --shots-dir DIR                            where the button and F12 save (default screenshots/)
  --ui-script "click ID; type TEXT; key enter; wait N; shot FILE; ..."
  --reset (ignore the saved state)  --no-save (do not save it on exit)
)";
    // The overlay names come from the catalogue.
    const std::string mark = "%OVERLAYS%";
    help.replace(help.find(mark), mark.size(), overlayNames(false));
    return help;
}

Result<cli::Args> parseInspectorArgs(const std::vector<std::string>& argv) {
    return cli::parseArgs(argv, kValued, kFlags);
}

Result<void> applyInspectorArgs(const cli::Args& a, ui::InspectorState& s, RunOptions& run) {
    run.reset = a.flags.count("--reset") > 0;
    run.noSave = a.flags.count("--no-save") > 0;
    run.fit = a.flags.count("--fit") > 0;
    if (!a.positional.empty()) return makeError("unexpected argument '" + a.positional.front() + "' (see glyphscope --help).");
    if (a.has("--font")) {
        std::error_code ec;
        auto abs = std::filesystem::absolute(a.get("--font"), ec);
        s.doc.fontPath = ec ? a.get("--font") : abs.string();
    }
    if (a.has("--face")) {
        auto f = parseInteger("--face", a.get("--face"), 0, 1 << 16);
        if (!f.ok()) return makeError(f.error());
        s.doc.face = f.value();
    }
    if (a.has("--text")) s.doc.text = a.get("--text");
    // Shaping options replace the saved ones only where given; the variations are checked
    // against the font's axes by runInspector once the font is known.
    for (const char* k : {"--features", "--script", "--language", "--direction"})
        if (a.has(k)) {
            auto o = cli::readShapingOptions(a);
            if (!o.ok()) return makeError(o.error());
            if (a.has("--features")) s.doc.shaping.features = o.value().features;
            if (a.has("--script")) s.doc.shaping.script = o.value().script;
            if (a.has("--language")) s.doc.shaping.language = o.value().language;
            if (a.has("--direction")) s.doc.shaping.direction = o.value().direction;
            break;
        }
    if (a.has("--variations")) {
        auto v = parseVariations(a.get("--variations"));
        if (!v.ok()) return makeError(v.error());
        s.doc.variations = v.value();
    } else if (a.has("--font")) {
        s.doc.variations.clear();  // the saved instance was of the saved font
    }
    if (a.has("--size")) {
        auto v = parseNumber("--size", a.get("--size"), 1, 2000);
        if (!v.ok()) return makeError(v.error());
        s.doc.sizePx = v.value();
    }
    for (const char* k : {"--fg", "--bg"})
        if (a.has(k)) {
            auto c = cli::parseColour(k, a.get(k));
            if (!c.ok()) return makeError(c.error());
            auto& dst = std::string(k) == "--fg" ? s.doc.fg : s.doc.bg;
            for (int i = 0; i < 3; ++i) dst[i] = static_cast<float>(c.value()[i]);
        }
    if (a.has("--method") && a.has("--compare")) return makeError("--method and --compare cannot be combined.");
    if (a.has("--method")) {
        auto m = cli::parseMethod(a.get("--method"), "--method");
        if (!m.ok()) return makeError(m.error());
        s.paneCount = 1;
        s.activePane = 0;
        s.panes[0].method = m.value();
    }
    if (a.has("--compare")) {
        auto list = cli::splitList(a.get("--compare"));
        if (list.size() != 2 && list.size() != 4) return makeError("--compare: give 2 or 4 methods, e.g. sdf,atlas.");
        for (std::size_t i = 0; i < list.size(); ++i) {
            auto m = cli::parseMethod(list[i], "--compare");
            if (!m.ok()) return makeError(m.error());
            s.panes[i].method = m.value();
        }
        s.paneCount = static_cast<int>(list.size());
        s.activePane = 0;
    }
    for (const auto& set : a.sets) {
        std::string assignment = set;
        int only = -1;
        if (auto colon = set.find(':'); colon != std::string::npos && colon < set.find('=')) {
            auto n = parseInteger("--set", set.substr(0, colon), 1, s.paneCount);
            if (!n.ok()) return makeError("--set '" + set + "': the pane must be 1 to " + std::to_string(s.paneCount) + ".");
            only = n.value() - 1;
            assignment = set.substr(colon + 1);
        }
        auto eq = assignment.find('=');
        if (eq == std::string::npos) return makeError("--set '" + set + "': expected key=value.");
        std::string key = assignment.substr(0, eq);
        if (!findParam(key)) return makeError("--set: unknown key '" + key + "' (glyphscope methods lists them).");
        bool used = false;
        for (int i = 0; i < s.paneCount; ++i)
            if (only < 0 || only == i)
                for (const auto& k : paramsOf(s.panes[i].method)) used = used || k == key;
        if (!used) return makeError("--set " + key + ": no pane's method uses this key.");
        for (int i = 0; i < s.paneCount; ++i) {
            if (only >= 0 && only != i) continue;
            auto r = applySetting(s.panes[i].settings, assignment);
            if (!r.ok()) return makeError(r.error());
        }
    }
    if (a.has("--rotate")) {
        auto r = parseNumber("--rotate", a.get("--rotate"), -360, 360);
        if (!r.ok()) return makeError(r.error());
        s.view.rotateDeg = r.value();
        s.view.world = false;
    }
    if (a.has("--camera")) {
        if (a.has("--rotate")) return makeError("--rotate and --camera cannot be combined.");
        auto c = cli::parseTuple("--camera", a.get("--camera"), 3);
        if (!c.ok()) return makeError(c.error());
        auto v = c.value();
        if (std::abs(v[0]) > 85 || std::abs(v[1]) > 85 || v[2] < 0.2 || v[2] > 20)
            return makeError("--camera: yaw and pitch within ±85 degrees, distance 0.2–20 pane heights.");
        s.view.world = true;
        s.view.yawDeg = v[0], s.view.pitchDeg = v[1], s.view.distance = v[2];
    }
    if (a.has("--zoom")) {
        auto z = parseNumber("--zoom", a.get("--zoom"), 1e-3, 1e4);
        if (!z.ok()) return makeError(z.error());
        s.view.zoom = z.value();
    }
    if (a.has("--pan")) {
        auto p = cli::parseTuple("--pan", a.get("--pan"), 2);
        if (!p.ok()) return makeError(p.error());
        s.view.panX = p.value()[0], s.view.panY = p.value()[1];
    }
    if (a.has("--overlay")) {
        auto list = parseOverlayList("--overlay", a.get("--overlay"), false);
        if (!list.ok()) return makeError(list.error());
        s.overlays = ui::OverlayState{};
        for (Overlay o : list.value()) s.overlays.set(o, true);
    }
    if (a.has("--loupe")) {
        auto p = cli::parseTuple("--loupe", a.get("--loupe"), 2);
        if (!p.ok()) return makeError(p.error());
        s.loupe.enabled = s.loupe.pinned = true;
        s.loupe.pinX = static_cast<int>(p.value()[0]), s.loupe.pinY = static_cast<int>(p.value()[1]);
    }
    if (a.has("--window")) {
        const std::string v = a.get("--window");
        auto parts = cli::splitList(v, 'x');
        bool ok = parts.size() == 2;
        int size[2] = {0, 0};
        for (int i = 0; ok && i < 2; ++i) {
            auto n = parseInteger("--window", parts[i], i ? 240 : 320, 8192);
            ok = n.ok();
            if (ok) size[i] = n.value();
        }
        if (!ok) return makeError("--window: '" + v + "' must be WxH, e.g. 1280x800 (at least 320x240).");
        s.windowW = size[0], s.windowH = size[1];
    }
    if (a.has("--panel-width")) {
        auto p = parseNumber("--panel-width", a.get("--panel-width"), 200, 2000);
        if (!p.ok()) return makeError(p.error());
        s.panelWidth = static_cast<float>(p.value());
    }
    if (a.has("--screenshot")) run.screenshot = a.get("--screenshot");
    if (a.has("--frames")) {
        auto n = parseInteger("--frames", a.get("--frames"), 1, 100000);
        if (!n.ok()) return makeError(n.error());
        run.frames = n.value();
    }
    if (a.has("--ui-script")) run.script = a.get("--ui-script");
    if (a.has("--shots-dir")) run.shotsDir = a.get("--shots-dir");
    return {};
}

}  // namespace gs::inspector
