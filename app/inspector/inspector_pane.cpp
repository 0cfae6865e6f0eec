#include "inspector_pane.h"

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "inspector_overlays.h"
#include "overlays.h"
#include "scene_reference.h"
#include "stopwatch.h"

namespace gs::inspector {

namespace {

using Clock = std::chrono::steady_clock;

// How often an unchanged pane is drawn again to refresh its draw time.
constexpr double kRetimeMs = 250;

// Colours go through 8 bits, so the view matches the `--fg/--bg rrggbb` of its command.
glm::vec4 quantised(const std::array<float, 3>& c) {
    glm::vec4 v(1.0f);
    for (int k = 0; k < 3; ++k) v[k] = std::round(std::clamp(c[k], 0.0f, 1.0f) * 255.0f) / 255.0f;
    return v;
}

std::string matrixKey(const glm::mat4& m) {
    std::string s(sizeof m, '\0');
    std::memcpy(s.data(), &m, sizeof m);
    return s;
}

Result<cli::TextScene> layout(const std::shared_ptr<const Font>& font, const std::string& text, double sizePx,
                              const ShapingOptions& shaping) {
    if (text.empty()) {
        cli::TextScene ts;
        ts.scene.font = font;
        ts.scene.sizePx = sizePx;
        return ts;
    }
    // Width and height are the pane's business; 1 × 1 skips makeTextScene's fitting.
    return cli::makeTextScene(font, text, sizePx, 1, 1, nullptr, shaping);
}

/// "glyph 'f_f_i' (2649): 'ffi' U+0066 U+0066 U+0069" for the glyph whose outline box, mapped
/// to the image, holds `p` (the smallest such box), or "" between glyphs.
std::string glyphAt(const Font& font, const TextLayout& layout, const std::function<Vec2(Vec2)>& toImage, Vec2 p) {
    const PlacedGlyph* best = nullptr;
    double bestArea = 1e300;
    const double s = layout.sizePx;
    for (const auto& g : layout.glyphs) {
        auto glyph = font.glyph(g.glyph);
        if (!glyph.ok()) continue;
        Box em = glyph.value()->outline.bounds(), img;
        for (Vec2 c : {em.lo, em.hi, Vec2(em.lo.x, em.hi.y), Vec2(em.hi.x, em.lo.y)})
            img.add(toImage(Vec2(g.penPx.x + s * c.x, g.penPx.y - s * c.y)));
        if (img.empty() || p.x < img.lo.x || p.x > img.hi.x || p.y < img.lo.y || p.y > img.hi.y) continue;
        double area = img.size().x * img.size().y;
        if (area < bestArea) best = &g, bestArea = area;
    }
    if (!best) return "";
    std::string chars, codes;
    for (char32_t c : clusterText(layout, best->cluster)) {
        chars += encodeUtf8(c);
        char b[16];
        std::snprintf(b, sizeof b, " U+%04X", static_cast<unsigned>(c));
        codes += b;
    }
    return "glyph '" + font.glyph(best->glyph).value()->name + "' (" + std::to_string(best->glyph) + "): '" + chars + "'" +
           codes + ", character " + std::to_string(best->cluster) + " of the text";
}

}  // namespace

glm::mat4 paneTransform(const ui::InspectorState& s, int width, int height) {
    const ui::ViewState& v = s.view;
    glm::mat4 z = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(v.panX), static_cast<float>(v.panY), 0)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(static_cast<float>(v.zoom), static_cast<float>(v.zoom), 1));
    glm::mat4 base = v.world ? cameraTransform(width, height, v.yawDeg, v.pitchDeg, v.distance)
                             : imageTransform(width, height, v.rotateDeg);
    return base * z;
}

PaneView::~PaneView() {
    job_.reset();  // cancels and joins the worker before the renderer it reads goes
    if (timerQuery_) glDeleteQueries(1, &timerQuery_);
}

std::string PaneView::buildKey(const ui::PaneState& want, const Font* font) const {
    char ptr[32];
    std::snprintf(ptr, sizeof ptr, "%p", static_cast<const void*>(font));
    std::string k = want.method + "|" + ptr;
    for (const auto& [key, value] : ui::paneParams(want)) k += "|" + key + "=" + value;
    return k;
}

namespace {

std::string sceneKeyOf(const Font* font, double sizePx, const std::string& text, const ShapingOptions& o) {
    char ptr[32];
    std::snprintf(ptr, sizeof ptr, "%p", static_cast<const void*>(font));
    return std::string(ptr) + "|" + std::to_string(sizePx) + "|" + o.features + "|" + o.script + "|" + o.language + "|" +
           directionName(o.direction) + "|" + text;
}

}  // namespace

void PaneView::failBuild(const std::string& key, const std::string& why) {
    status.error = jobWant_.method + ": " + why;
    failedKey_ = key;
}

void PaneView::startRendererJob(const ui::PaneState& want, const std::shared_ptr<const Font>& font,
                                const std::string& text, double sizePx, const ShapingOptions& shaping,
                                const std::string& key) {
    jobWant_ = want;
    jobFont_ = font;
    jobSceneKey_ = sceneKeyOf(font.get(), sizePx, text, shaping);
    status.label = methodLabel(want.method, want.settings);
    changeStart_ = Clock::now();
    // Shaders compile here, on the GL thread (or come from the cache); the CPU stage goes to the worker.
    auto made = createRenderer(want.method, want.settings, cache);
    if (!made.ok()) return failBuild(key, made.error());
    auto ts = layout(font, text, sizePx, shaping);
    if (!ts.ok()) return failBuild(key, ts.error());
    MethodRenderer* r = made.value().get();
    job_ = std::make_unique<BuildJob>(BuildJob::Kind::Renderer, key, std::move(made.value()), r, std::move(ts.value()));
}

void PaneView::startSceneJob(const std::string& text, double sizePx, const ShapingOptions& shaping,
                             const std::string& key) {
    auto ts = layout(builtFont_, text, sizePx, shaping);
    if (!ts.ok()) {
        status.error = ts.error();
        failedSceneKey_ = key;
        return;
    }
    job_ = std::make_unique<BuildJob>(BuildJob::Kind::Scene, key, nullptr, renderer_.get(), std::move(ts.value()));
}

void PaneView::finishJob(bool wanted) {
    std::unique_ptr<BuildJob> job = std::move(job_);
    auto prepared = job->take();
    status.buildFrames = job->frames;
    // A superseded build is dropped (its renderer is destroyed here, on the GL thread).
    if (!wanted || job->cancelled()) return;
    if (job->kind() == BuildJob::Kind::Renderer) {
        const std::string& key = job->key();
        if (!prepared.ok()) return failBuild(key, prepared.error());
        std::unique_ptr<MethodRenderer> fresh = job->releaseFresh();
        auto set = fresh->upload(job->scene().scene, std::move(prepared.value()));
        if (!set.ok()) return failBuild(key, set.error());
        std::string err = glErrorText();
        if (!err.empty()) return failBuild(key, err + " while building.");
        renderer_ = std::move(fresh);
        builtFont_ = jobFont_;
        builtKey_ = key;
        failedKey_.clear();
        scene_ = std::move(job->scene());
        sceneKey_ = jobSceneKey_;
        failedSceneKey_.clear();
        ++generation_;
        changeGeneration_ = generation_;
        ++status.builds;
        status.error.clear();
        status.builtMethod = jobWant_.method;
        status.label = methodLabel(jobWant_.method, jobWant_.settings);
        status.rebuildMs = 1000 * job->seconds();
        status.stats = renderer_->stats();
        noteCurves();
        if (const MethodInfo* m = findMethod(renderer_->id())) status.available = overlaysAvailable(*m);
        status.drawMs = 0;
        return;
    }
    if (!prepared.ok()) {
        status.error = status.builtMethod + ": " + prepared.error();
        failedSceneKey_ = job->key();
        return;
    }
    auto set = renderer_->upload(job->scene().scene, std::move(prepared.value()));
    if (!set.ok()) {
        status.error = status.builtMethod + ": " + set.error();
        failedSceneKey_ = job->key();
        // Put the last good scene back, so the renderer can still draw.
        if (scene_) (void)renderer_->setScene(scene_->scene);
        return;
    }
    status.error.clear();
    scene_ = std::move(job->scene());
    sceneKey_ = job->key();
    failedSceneKey_.clear();
    ++generation_;
    status.stats = renderer_->stats();
    noteCurves();
    status.rebuildMs = 1000 * job->seconds();
}

void PaneView::noteCurves() {
    std::vector<uint32_t> glyphs;
    for (const auto& g : scene_->scene.glyphs) glyphs.push_back(g.glyph);
    auto drawn = drawnCurvesFont(builtFont_, status.stats);
    const Font& font = drawn.ok() ? *drawn.value() : *builtFont_;  // the sibling loaded for the build
    status.curves = curveApproximation(font, glyphs);
    status.worstCurveGlyph = status.curves.errorEm > 0 ? font.glyph(status.curves.worstGlyph).value()->name : "";
}

void PaneView::update(const ui::PaneState& want, const std::shared_ptr<const Font>& font, const std::string& text,
                      double sizePx, const ShapingOptions& shaping) {
    const std::string key = buildKey(want, font.get());
    const bool rebuild = key != builtKey_ && key != failedKey_;
    auto wantedScene = [&] { return sceneKeyOf(builtFont_.get(), sizePx, text, shaping); };
    if (job_) {
        ++job_->frames;
        bool wanted = job_->kind() == BuildJob::Kind::Renderer ? job_->key() == key
                                                               : !rebuild && job_->key() == wantedScene();
        if (!wanted) job_->cancel();
        if (job_->finished()) finishJob(wanted);
    }
    if (!job_) {
        if (key != builtKey_ && key != failedKey_) {
            startRendererJob(want, font, text, sizePx, shaping, key);
        } else if (renderer_) {
            std::string sk = wantedScene();
            if (sk != sceneKey_ && sk != failedSceneKey_) startSceneJob(text, sizePx, shaping, sk);
        }
    }
    status.building = job_ != nullptr;
    status.buildStage = job_ ? job_->stage() : "";
    status.buildFraction = job_ ? job_->fraction() : 0;
    status.buildSeconds = job_ ? job_->seconds() : 0;
}

void PaneView::readTimer() {
    if (!timerPending_) return;
    GLint available = 0;
    glGetQueryObjectiv(timerQuery_, GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) return;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(timerQuery_, GL_QUERY_RESULT, &ns);
    timerPending_ = false;
    double ms = static_cast<double>(ns) / 1e6;
    status.drawMs = status.drawMs > 0 ? 0.9 * status.drawMs + 0.1 * ms : ms;
}

void PaneView::drawDirect(const PaneFrame& f) {
    const ui::InspectorState& s = *f.state;
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glm::vec4 bg = quantised(s.doc.bg);
    glClearColor(bg.r, bg.g, bg.b, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (!renderer_ || !scene_) return;
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    DrawParams p;
    p.transform = f.transform;
    p.viewportPx = glm::vec2(f.width, f.height);
    p.color = quantised(s.doc.fg);
    const DebugView view = s.overlays.debugView();
    if (view != DebugView::None && renderer_->supports(view)) p.debug = view;
    if (f.software) {
        // llvmpipe's timer queries are wrong: wall clock around the draw and glFinish.
        glFinish();
        auto start = Clock::now();
        renderer_->draw(p);
        glFinish();
        double ms = msSince(start);
        status.drawMs = status.drawMs > 0 ? 0.9 * status.drawMs + 0.1 * ms : ms;
    } else {
        if (!timerQuery_) glGenQueries(1, &timerQuery_);
        readTimer();
        bool timing = !timerPending_;
        if (timing) glBeginQuery(GL_TIME_ELAPSED, timerQuery_);
        renderer_->draw(p);
        if (timing) glEndQuery(GL_TIME_ELAPSED), timerPending_ = true;
    }
    glDisable(GL_BLEND);
}

void PaneView::render(const PaneFrame& f) {
    renderImage(f);
    // The first frame that shows a new renderer: the time since its change was seen.
    if (changeGeneration_ == generation_ && renderer_) {
        status.changeMs = msSince(changeStart_);
        changeGeneration_ = -1;
    }
}

void PaneView::renderImage(const PaneFrame& f) {
    const ui::InspectorState& s = *f.state;
    paneIndex_ = f.pane;
    status.width = f.width;
    status.height = f.height;
    target.resize(f.width, f.height);
    const ui::OverlayState& o = s.overlays;
    // A CPU composite (any overlay but a renderer debug view) that the built method can show.
    auto shown = [&](Overlay id) { return o.has(id) && status.available[static_cast<std::size_t>(id)]; };
    bool cpu = false;
    for (const auto& row : overlayCatalogue())
        cpu = cpu || (row.kind != OverlayKind::DebugView && o.has(row.id) &&
                      (row.needs == OverlayNeeds::Nothing || shown(row.id)));
    status.errorRmse = -1;
    char head[160];
    std::snprintf(head, sizeof head, "%d|%dx%d|%s|%.4f,%.4f,%.4f|%.4f,%.4f,%.4f", generation_, f.width, f.height,
                  o.key().c_str(), s.doc.fg[0], s.doc.fg[1], s.doc.fg[2], s.doc.bg[0], s.doc.bg[1], s.doc.bg[2]);
    std::string key = head + matrixKey(f.transform) + (renderer_ ? "" : "none");
    if (!cpu || !renderer_ || !scene_) {
        compositeKey_.clear();
        // An unchanged picture is redrawn only to keep the draw time current, a few times a second.
        if (key == directKey_ && msSince(lastDirect_) < kRetimeMs) return;
        directKey_ = key;
        lastDirect_ = Clock::now();
        drawDirect(f);
        return;
    }
    directKey_.clear();
    if (key == compositeKey_) {
        status.errorRmse = lastRmse_;
        return;
    }
    compositeKey_ = key;
    RenderRequest req;
    req.width = f.width;
    req.height = f.height;
    req.transform = f.transform;
    req.fg = quantised(s.doc.fg);
    req.bg = quantised(s.doc.bg);
    // What `render --overlay` draws (debug views, composites) goes to renderWithOverlays; the
    // inspector-only ones are drawn over its image below.
    std::vector<Overlay> list;
    for (const auto& row : overlayCatalogue())
        if (row.commandLine() && o.has(row.id) && (row.needs == OverlayNeeds::Nothing || shown(row.id)))
            list.push_back(row.id);
    cli::OverlayContext oc{*builtFont_, *scene_, req, *renderer_, scratch_, s.view.zoom * (s.view.world ? 4.0 : 1.0)};
    Result<cli::OutputImage> image = makeError("not drawn");
    std::vector<std::vector<Vec2>> draws;
    if (o.has(Overlay::Wireframe)) draws = captureDrawnTriangles([&] { image = cli::renderWithOverlays(oc, list, true); });
    else image = cli::renderWithOverlays(oc, list, true);
    if (!image.ok()) {
        status.error = image.error();
        drawDirect(f);
        return;
    }
    std::vector<uint8_t>& rgb = image.value().pixels;
    lastRmse_ = image.value().error ? image.value().error->rmse : -1;
    status.errorRmse = lastRmse_;
    if (shown(Overlay::Field) || shown(Overlay::Selector))
        drawFieldTexels(rgb, f.width, f.height, *renderer_, scene_->scene, f.transform, o.has(Overlay::Selector) ? 1 : 0);
    if (o.has(Overlay::Corners)) {
        const ui::PaneState& pane = s.panes[paneIndex_];
        // The threshold the method's row names (msdf.angle for msdf, hybrid.theta_max otherwise).
        const MethodInfo* m = findMethod(pane.method);
        const ParamSpec* threshold = findParam(m ? m->cornerKey : "hybrid.theta_max");
        double theta = threshold ? threshold->read(pane.settings) : pane.settings.hybrid.thetaMaxDeg;
        drawCorners(rgb, f.width, f.height, scene_->scene, theta, layoutToImage(f.transform, f.width, f.height));
    }
    if (o.has(Overlay::Wireframe)) drawWireframe(rgb, f.width, f.height, draws, layoutToImage(f.transform, f.width, f.height));
    target.upload(rgb, 3);
}

ui::LoupeData PaneView::sampleLoupe(const PaneFrame& f, int cx, int cy, int r) {
    ui::LoupeData d;
    if (!renderer_ || !scene_ || f.width <= 0 || f.height <= 0) return d;
    std::string key = std::to_string(generation_) + "|" + std::to_string(f.width) + "x" + std::to_string(f.height) +
                      matrixKey(f.transform);
    if (key != cleanKey_) {
        // The rendered coverage comes from a black-on-white draw, whatever the colours and overlays.
        RenderRequest req;
        req.width = f.width;
        req.height = f.height;
        req.transform = f.transform;
        auto rgba = renderRgba(*renderer_, scratch_, req);
        if (!rgba.ok()) return d;
        cleanGrey_ = greyFromRgba(rgba.value(), f.width, f.height);
        cleanKey_ = key;
    }
    std::string lkey = key + "|" + std::to_string(cx) + "," + std::to_string(cy) + "," + std::to_string(r) + "|" +
                       compositeKey_;
    if (lkey == loupeKey_) return loupe_;
    int n = 2 * r + 1, x0 = cx - r, y0 = cy - r;
    d.valid = true;
    d.centreX = cx, d.centreY = cy, d.radius = r;
    d.pixels.resize(static_cast<std::size_t>(n) * n);
    CoverageImage ref(n, n);
    std::vector<PlacedOutline> placed;
    for (const auto& g : scene_->scene.glyphs) placed.push_back({g.glyph, g.penPx});
    auto toImage = layoutToImage(f.transform, f.width, f.height);
    rasterizeScene(*builtFont_, placed, scene_->scene.sizePx,
                   [&](Vec2 p) { return toImage(p) - Vec2(x0, y0); }, f.state->view.zoom * (f.state->view.world ? 4.0 : 1.0),
                   ref);
    // What is on screen, clipped to the pane.
    int rx0 = std::max(0, x0), ry0 = std::max(0, y0), rx1 = std::min(f.width, x0 + n), ry1 = std::min(f.height, y0 + n);
    std::vector<uint8_t> shown;
    if (rx1 > rx0 && ry1 > ry0) shown = target.read(rx0, ry0, rx1 - rx0, ry1 - ry0);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            ui::LoupePixel& p = d.pixels[static_cast<std::size_t>(y) * n + x];
            int ix = x0 + x, iy = y0 + y;
            p.reference = std::clamp(ref.at(x, y), 0.0, 1.0);
            bool inside = ix >= 0 && iy >= 0 && ix < f.width && iy < f.height;
            p.rendered = inside ? 1.0 - cleanGrey_.at(ix, iy) / 255.0 : 0.0;
            if (inside && ix >= rx0 && ix < rx1 && iy >= ry0 && iy < ry1) {
                const uint8_t* c = &shown[(static_cast<std::size_t>(iy - ry0) * (rx1 - rx0) + (ix - rx0)) * 4];
                for (int k = 0; k < 3; ++k) p.rgb[k] = c[k] / 255.0f;
            } else {
                for (int k = 0; k < 3; ++k) p.rgb[k] = 0.2f;
            }
        }
    d.methodValue = methodValueAt(*renderer_, scene_->scene, f.transform, f.width, f.height, Vec2(cx + 0.5, cy + 0.5));
    d.glyphInfo = glyphAt(*builtFont_, scene_->layout, toImage, Vec2(cx + 0.5, cy + 0.5));
    loupeKey_ = lkey;
    loupe_ = d;
    return d;
}

}  // namespace gs::inspector
