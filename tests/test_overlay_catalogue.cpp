// The overlay catalogue (core/overlay_catalogue.h) and what iterates it: `--overlay` parsing
// of both fronts, the saved state, copy-as-command and the redraw key.
#include <gtest/gtest.h>

#include <set>

#include "inspector_command.h"
#include "inspector_options.h"
#include "inspector_persist.h"
#include "overlay_catalogue.h"
#include "test_helpers.h"

namespace {

using gs::Overlay;
using gs::OverlayKind;

gs::ui::InspectorState inspectorWith(const std::vector<std::string>& argv) {
    gs::ui::InspectorState s;
    auto a = gs::inspector::parseInspectorArgs(argv);
    EXPECT_TRUE(a.ok()) << a.error();
    gs::inspector::RunOptions run;
    if (a.ok()) {
        auto r = gs::inspector::applyInspectorArgs(a.value(), s, run);
        EXPECT_TRUE(r.ok()) << r.error();
    }
    return s;
}

}  // namespace

TEST(OverlayCatalogue, RowsFollowTheEnumerationWithUniqueNames) {
    const auto& rows = gs::overlayCatalogue();
    ASSERT_EQ(rows.size(), gs::kOverlayCount);
    std::set<std::string> names;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(rows[i].id), i) << rows[i].name;
        EXPECT_TRUE(names.insert(rows[i].name).second) << rows[i].name;
        EXPECT_FALSE(rows[i].label.empty()) << rows[i].name;
        EXPECT_EQ(rows[i].kind == OverlayKind::DebugView, rows[i].view != gs::DebugView::None) << rows[i].name;
        EXPECT_EQ(gs::findOverlay(rows[i].name), &rows[i]);
    }
    EXPECT_EQ(gs::overlayNames(true), "regions, cost, bands, error, points");
}

TEST(OverlayCatalogue, ParsingKnowsEachFrontsOverlays) {
    auto cli = gs::parseOverlayList("--overlay", "error,regions", true);
    ASSERT_TRUE(cli.ok()) << cli.error();
    EXPECT_EQ(cli.value(), (std::vector<Overlay>{Overlay::Error, Overlay::Regions}));
    EXPECT_TRUE(gs::parseOverlayList("--overlay", "", true).value().empty());
    // render has no inspector-only overlay; the error lists what it has.
    auto wire = gs::parseOverlayList("--overlay", "wireframe", true);
    ASSERT_FALSE(wire.ok());
    EXPECT_EQ(wire.error(), "--overlay: unknown overlay 'wireframe' (regions, cost, bands, error, points).");
    EXPECT_TRUE(gs::parseOverlayList("--overlay", "wireframe,selector", false).ok());
    EXPECT_FALSE(gs::parseOverlayList("--overlay", "error,,points", false).ok());
    EXPECT_FALSE(gs::parseOverlayList("--overlay", "Error", false).ok());
}

TEST(OverlayCatalogue, GroupsHoldOneOverlayAndMethodsSayWhatTheyHave) {
    gs::OverlaySet o;
    o.set(Overlay::Regions, true);
    o.set(Overlay::Cost, true);
    EXPECT_FALSE(o.has(Overlay::Regions));
    EXPECT_EQ(o.debugView(), gs::DebugView::Cost);
    o.set(Overlay::Field, true);
    o.set(Overlay::Selector, true);
    EXPECT_FALSE(o.has(Overlay::Field));
    o.set(Overlay::Error, true);
    o.set(Overlay::Points, true);
    EXPECT_TRUE(o.has(Overlay::Error) && o.has(Overlay::Points) && o.has(Overlay::Cost) && o.has(Overlay::Selector));
    // The redraw key tells every row apart.
    std::set<std::string> keys;
    for (const auto& row : gs::overlayCatalogue()) {
        gs::OverlaySet one;
        one.set(row.id, true);
        keys.insert(one.key());
    }
    EXPECT_EQ(keys.size(), gs::kOverlayCount);
    auto has = [](const char* method, Overlay ov) { return gs::overlayAvailable(ov, *gs::findMethod(method)); };
    EXPECT_TRUE(has("slug", Overlay::Cost));
    EXPECT_FALSE(has("slug", Overlay::Regions));
    EXPECT_FALSE(has("slug", Overlay::Field));
    EXPECT_TRUE(has("hybrid-stencil", Overlay::Field));
    EXPECT_FALSE(has("hybrid-stencil", Overlay::Selector));
    EXPECT_TRUE(has("hybrid-combined", Overlay::Selector));
    EXPECT_TRUE(has("atlas", Overlay::Error));
}

TEST(OverlayCatalogue, InspectorOptionsStateAndCommandIterateTheRows) {
    auto s = inspectorWith({"--method", "hybrid-combined", "--overlay", "selector,regions,error,wireframe"});
    EXPECT_TRUE(s.overlays.has(Overlay::Selector));
    EXPECT_EQ(s.overlays.debugView(), gs::DebugView::Regions);
    // Saved and loaded back: the same overlays, every row by name.
    nlohmann::json j = gs::inspector::stateToJson(s);
    for (const auto& row : gs::overlayCatalogue()) EXPECT_TRUE(j["overlays"].contains(row.name)) << row.name;
    gs::ui::InspectorState back;
    std::vector<std::string> warnings;
    gs::inspector::stateFromJson(j, back, warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(back.overlays, s.overlays);
    // A state saved before the catalogue: the debug view by name, the selector as field channel 1.
    nlohmann::json old = {{"overlays", {{"error", true}, {"field", true}, {"field_channel", 1}, {"debug", "cost"}}}};
    gs::ui::InspectorState legacy;
    gs::inspector::stateFromJson(old, legacy, warnings);
    EXPECT_TRUE(legacy.overlays.has(Overlay::Error));
    EXPECT_TRUE(legacy.overlays.has(Overlay::Selector));
    EXPECT_EQ(legacy.overlays.debugView(), gs::DebugView::Cost);
    // Copy as command: the overlays render has, that the method shows; not wireframe or selector.
    auto font = gs::Font::load(gs::test::fontPath("OpenSans-Regular.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    auto available = gs::overlaysAvailable(*gs::findMethod("hybrid-combined"));
    std::string cmd = gs::inspector::renderCommand(s, 0, *font.value(), 200, 100, available);
    EXPECT_NE(cmd.find(" --overlay regions,error "), std::string::npos) << cmd;
    auto slug = gs::overlaysAvailable(*gs::findMethod("slug"));
    cmd = gs::inspector::renderCommand(s, 0, *font.value(), 200, 100, slug);
    EXPECT_NE(cmd.find(" --overlay error "), std::string::npos) << "slug has no regions view: " << cmd;
}
