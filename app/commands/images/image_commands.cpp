#include "image_commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "commands.h"
#include "image_io.h"
#include "offscreen_render.h"
#include "overlays.h"
#include "scene_reference.h"
#include "session.h"
#include "text_scene.h"
#include "text_shaper.h"

namespace gs::cli {

namespace {

// One settings struct for one method from --set; sweeps are not allowed here.
Result<Settings> singleSettings(const std::string& method, const std::vector<std::string>& sets) {
    auto v = expandVariants({method}, sets);
    if (!v.ok()) return makeError(v.error());
    if (v.value().size() != 1) return makeError("--set: render draws one variant; give one value per key.");
    return v.value().front().settings;
}

Result<Settings> settingsForMethods(const std::vector<std::string>& methods, const std::vector<std::string>& sets) {
    auto v = expandVariants(methods, sets);
    if (!v.ok()) return makeError(v.error());
    Settings s;
    for (const auto& var : v.value())
        for (const auto& [k, val] : var.swept) (void)findParam(k)->set(s, val);
    return s;
}

// The text's scene; a glyph that the font has but cannot load is a bad font: a runtime error
// (exit 1), where makeTextScene's other complaints (an image past the size limit) are usage errors.
int textScene(const std::shared_ptr<const Font>& font, const TextOptions& t, bool fit, std::optional<TextScene>& out) {
    bool layoutFailed = false;
    auto ts = fit ? makeTextScene(font, t.text, t.sizePx, 0, 0, nullptr, t.shaping, &layoutFailed)
                  : makeTextScene(font, t.text, t.sizePx, t.width, t.height, t.hasOrigin ? &t.origin : nullptr,
                                  t.shaping, &layoutFailed);
    if (!ts.ok()) return fail(layoutFailed ? kExitRuntime : kExitUsage, ts.error());
    for (char32_t c : ts.value().layout.missing) {
        char b[16];
        std::snprintf(b, sizeof b, "%04X", static_cast<unsigned>(c));
        warn(font->fileName() + " has no glyph for U+" + b + " '" + encodeUtf8(c) + "'; drawn as .notdef.");
    }
    for (const auto& f : featuresMissingFrom(*font, t.shaping.features))
        warn(font->fileName() + " has no feature '" + f + "' (in neither GSUB nor GPOS): it changes nothing.");
    out = ts.value();
    return kExitOk;
}

std::vector<uint32_t> sceneGlyphs(const Scene& scene) {
    std::vector<uint32_t> out;
    for (const auto& g : scene.glyphs) out.push_back(g.glyph);
    return out;
}

}  // namespace

int runRender(const std::vector<std::string>& argv, const std::string&) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--method", "--size", "--text", "--width", "--height",
                                                 "--origin", "--face", "--set", "--rotate", "--camera", "--fg", "--bg",
                                                 "--overlay", "--out"}));
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    for (const char* k : {"--font", "--method", "--out"})
        if (!a.has(k)) return fail(kExitUsage, std::string("render: ") + k + " is required.");
    auto parsedMethod = parseMethod(a.get("--method"), "--method");
    if (!parsedMethod.ok()) return fail(kExitUsage, parsedMethod.error());
    const std::string method = parsedMethod.value();
    auto settings = singleSettings(method, a.sets);
    if (!settings.ok()) return fail(kExitUsage, settings.error());
    auto text = readTextOptions(a);
    if (!text.ok()) return fail(kExitUsage, text.error());
    double rotate = 0;
    if (a.has("--rotate")) {
        auto r = parseNumber("--rotate", a.get("--rotate"), -3600, 3600);
        if (!r.ok()) return fail(kExitUsage, r.error());
        rotate = r.value();
    }
    std::vector<double> camera;
    if (a.has("--camera")) {
        auto c = parseTuple("--camera", a.get("--camera"), 3);
        if (!c.ok()) return fail(kExitUsage, c.error());
        camera = c.value();
        if (std::abs(camera[0]) >= 89 || std::abs(camera[1]) >= 89 || camera[2] <= 0.05)
            return fail(kExitUsage, "--camera: yaw and pitch must be within ±89 degrees and the distance above 0.05.");
        if (rotate != 0) return fail(kExitUsage, "--rotate and --camera cannot be combined.");
    }
    bool colour = a.has("--fg") || a.has("--bg");
    glm::vec4 fg(0, 0, 0, 1), bg(1, 1, 1, 1);
    for (const char* k : {"--fg", "--bg"})
        if (a.has(k)) {
            auto c = parseColour(k, a.get(k));
            if (!c.ok()) return fail(kExitUsage, c.error());
            glm::vec4 v(c.value()[0], c.value()[1], c.value()[2], 1);
            (std::string(k) == "--fg" ? fg : bg) = v;
        }
    auto overlays = parseOverlayList("--overlay", a.get("--overlay"), true);
    if (!overlays.ok()) return fail(kExitUsage, overlays.error());

    std::unique_ptr<Session> session;
    if (int rc = Session::open(a, settings.value().font, session)) return rc;
    Session& s = *session;
    std::optional<TextScene> ts;
    if (int rc = textScene(s.font, text.value(), false, ts)) return rc;
    auto renderer = createRenderer(method, settings.value());
    if (!renderer.ok()) return fail(kExitRuntime, renderer.error());
    for (Overlay o : overlays.value())
        if (!overlaySupported(o, *renderer.value()))
            return fail(kExitUsage, "--overlay " + overlayInfo(o).name + ": method " + method + " has no such output.");
    auto fits = checkAtlasLimit(method, settings.value(), *s.font, sceneGlyphs(ts->scene), text.value().sizePx);
    if (!fits.ok()) return fail(kExitRuntime, fits.error());
    auto built = renderer.value()->setScene(ts->scene);
    if (!built.ok()) return fail(kExitRuntime, built.error());
    int W = ts->width, H = ts->height;
    RenderRequest req;
    req.width = W;
    req.height = H;
    req.transform = camera.empty() ? imageTransform(W, H, rotate) : cameraTransform(W, H, camera[0], camera[1], camera[2]);
    req.fg = fg;
    req.bg = bg;
    OffscreenTarget target;
    OverlayContext oc{*s.font, *ts, req, *renderer.value(), target, camera.empty() ? 1.0 : 4.0};
    auto image = renderWithOverlays(oc, overlays.value(), colour);
    if (!image.ok()) return fail(kExitRuntime, image.error());
    auto w = writePng(a.get("--out"), W, H, image.value().channels, image.value().pixels);
    if (!w.ok()) return fail(kExitRuntime, w.error());
    for (const auto& line : image.value().notes()) std::fprintf(stderr, "%s\n", line.c_str());
    return kExitOk;
}

int runReference(const std::vector<std::string>& argv, const std::string&) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--size", "--text", "--width", "--height", "--origin", "--face",
                                                 "--samples", "--out", "--set"}));
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    for (const char* k : {"--font", "--out"})
        if (!a.has(k)) return fail(kExitUsage, std::string("reference: ") + k + " is required.");
    auto text = readTextOptions(a);
    if (!text.ok()) return fail(kExitUsage, text.error());
    int samples = 0;
    std::string sm = a.get("--samples", "exact");
    if (sm != "exact") {
        auto n = parseInteger("--samples", sm, 1, 256);
        if (!n.ok()) return fail(kExitUsage, "--samples: '" + sm + "' must be exact or a whole number in [1, 256].");
        samples = n.value();
    }
    Settings st;
    for (const auto& set : a.sets) {
        if (set.rfind("font.", 0) != 0) return fail(kExitUsage, "--set: reference reads only font.* keys.");
        auto r = applySetting(st, set);
        if (!r.ok()) return fail(kExitUsage, r.error());
    }
    auto face = parseInteger("--face", a.get("--face", "0"), 0, 1 << 16);
    if (!face.ok()) return fail(kExitUsage, face.error());
    auto variations = readVariations(a);
    if (!variations.ok()) return fail(kExitUsage, variations.error());
    auto font = Font::load(a.get("--font"), face.value(), outlineToleranceEm(st.font));
    if (!font.ok()) return fail(kExitRuntime, font.error());
    std::shared_ptr<const Font> f = font.value();
    if (int rc = selectInstance(f, variations.value())) return rc;
    std::optional<TextScene> ts;
    if (int rc = textScene(f, text.value(), false, ts)) return rc;
    CoverageImage img(ts->width, ts->height);
    double size = text.value().sizePx;
    if (samples == 0) {
        std::vector<PlacedOutline> placed;
        for (const auto& g : ts->scene.glyphs) placed.push_back({g.glyph, g.penPx});
        rasterizeScene(*f, placed, size, [](Vec2 p) { return p; }, 1.0, img);
    } else {
        // Glyph by glyph, summed and clamped (glyphs of a line rarely overlap).
        CoverageImage one(img.width, img.height);
        for (const auto& g : ts->scene.glyphs) {
            rasterizeSupersampled(f->glyph(g.glyph).value()->outline, g.penPx, size, samples, one);
            for (std::size_t i = 0; i < img.coverage.size(); ++i)
                img.coverage[i] = std::min(1.0, img.coverage[i] + one.coverage[i]);
        }
    }
    GreyImage grey = toGrey(img);
    auto w = writePng(a.get("--out"), grey.width, grey.height, 1, grey.pixels);
    if (!w.ok()) return fail(kExitRuntime, w.error());
    return kExitOk;
}

int runCompare(const std::vector<std::string>& argv, const std::string&) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--methods", "--text", "--size", "--out", "--set", "--face"}));
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    for (const char* k : {"--font", "--out"})
        if (!a.has(k)) return fail(kExitUsage, std::string("compare: ") + k + " is required.");
    auto methods = parseMethods(a.get("--methods", "all"));
    if (!methods.ok()) return fail(kExitUsage, methods.error());
    auto text = readTextOptions(a);
    if (!text.ok()) return fail(kExitUsage, text.error());
    auto settings = settingsForMethods(methods.value(), a.sets);
    if (!settings.ok()) return fail(kExitUsage, settings.error());
    std::unique_ptr<Session> session;
    if (int rc = Session::open(a, settings.value().font, session)) return rc;
    Session& s = *session;
    std::optional<TextScene> ts;
    if (int rc = textScene(s.font, text.value(), true, ts)) return rc;
    // Rows: a label (drawn by our own reference rasterizer) above each method's render,
    // the exact reference first.
    std::vector<std::pair<std::string, GreyImage>> rows;
    int W = ts->width, H = ts->height;
    {
        CoverageImage ref(W, H);
        std::vector<PlacedOutline> placed;
        for (const auto& g : ts->scene.glyphs) placed.push_back({g.glyph, g.penPx});
        rasterizeScene(*s.font, placed, text.value().sizePx, [](Vec2 p) { return p; }, 1.0, ref);
        rows.emplace_back("Exact reference (area coverage)", toGrey(ref));
    }
    OffscreenTarget target;
    for (const auto& m : methods.value()) {
        auto r = createRenderer(m, settings.value());
        if (!r.ok()) return fail(kExitRuntime, r.error());
        auto fits = checkAtlasLimit(m, settings.value(), *s.font, sceneGlyphs(ts->scene), text.value().sizePx);
        if (!fits.ok()) return fail(kExitRuntime, fits.error());
        auto built = r.value()->setScene(ts->scene);
        if (!built.ok()) return fail(kExitRuntime, built.error());
        RenderRequest req;
        req.width = W;
        req.height = H;
        req.transform = imageTransform(W, H);
        auto rgba = renderRgba(*r.value(), target, req);
        if (!rgba.ok()) return fail(kExitRuntime, rgba.error());
        rows.emplace_back(methodLabel(m, settings.value()) + "  [" + m + "]", greyFromRgba(rgba.value(), W, H));
    }
    auto sheet = composeLabelledRows(rows);
    if (!sheet.ok()) return fail(kExitRuntime, sheet.error());
    auto w = writePng(a.get("--out"), sheet.value().width, sheet.value().height, 1, sheet.value().pixels);
    if (!w.ok()) return fail(kExitRuntime, w.error());
    std::printf("%s\n", a.get("--out").c_str());
    return kExitOk;
}

}  // namespace gs::cli
