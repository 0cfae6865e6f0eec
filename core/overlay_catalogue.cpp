#include "overlay_catalogue.h"

#include <algorithm>

namespace gs {

namespace {

constexpr int kDebugGroup = 1;  // one renderer output at a time
constexpr int kFieldGroup = 2;  // the field's texels or its selector

// One row per overlay, in Overlay order: id, name, kind, debug view, needs, group, label, tooltip.
std::vector<OverlayInfo> rows() {
    using K = OverlayKind;
    using N = OverlayNeeds;
    return {
        {Overlay::Regions, "regions", K::DebugView, DebugView::Regions, N::DebugView, kDebugGroup, "regions", ""},
        {Overlay::Cost, "cost", K::DebugView, DebugView::Cost, N::DebugView, kDebugGroup, "cost", ""},
        {Overlay::Bands, "bands", K::DebugView, DebugView::Bands, N::DebugView, kDebugGroup, "bands", ""},
        {Overlay::Error, "error", K::Composite, DebugView::None, N::Nothing, 0, "error vs exact reference", ""},
        {Overlay::Points, "points", K::Composite, DebugView::None, N::Nothing, 0,
         "control (red) and on-curve (green) points", ""},
        {Overlay::Corners, "corners", K::InspectorOnly, DebugView::None, N::Nothing, 0, "detected corners (orange)",
         "joints sharper than the method's corner threshold (its row's: msdf.angle for msdf, hybrid.theta_max otherwise)"},
        {Overlay::Wireframe, "wireframe", K::InspectorOnly, DebugView::None, N::Nothing, 0,
         "drawn triangles (quads, tiles, corner triangles)", ""},
        {Overlay::Field, "field", K::InspectorOnly, DebugView::None, N::Field, kFieldGroup, "distance-field texels",
         "the SDF/MSDF texture itself (the hybrids' SDF too), nearest-sampled, in place of the text"},
        {Overlay::Selector, "selector", K::InspectorOnly, DebugView::None, N::Selector, kFieldGroup, "selector texels",
         "hybrid-combined: the corner selector (grey); hybrid-error: its three scales as red, green, blue; Slug above 1/2"},
    };
}

}  // namespace

const std::vector<OverlayInfo>& overlayCatalogue() {
    // Indexed by Overlay: test OverlayCatalogue.RowsFollowTheEnumeration keeps the order.
    static const std::vector<OverlayInfo> c = rows();
    return c;
}

const OverlayInfo& overlayInfo(Overlay o) { return overlayCatalogue().at(static_cast<std::size_t>(o)); }

const OverlayInfo* findOverlay(const std::string& name) {
    for (const auto& o : overlayCatalogue())
        if (o.name == name) return &o;
    return nullptr;
}

std::string overlayNames(bool commandLineOnly) {
    std::string names;
    for (const auto& o : overlayCatalogue())
        if (!commandLineOnly || o.commandLine()) names += (names.empty() ? "" : ", ") + o.name;
    return names;
}

Result<std::vector<Overlay>> parseOverlayList(const std::string& option, const std::string& list, bool commandLineOnly) {
    std::vector<Overlay> out;
    if (list.empty()) return out;
    std::size_t start = 0;
    while (start <= list.size()) {
        std::size_t end = std::min(list.find(',', start), list.size());
        std::string name = list.substr(start, end - start);
        const OverlayInfo* o = findOverlay(name);
        if (!o || (commandLineOnly && !o->commandLine()))
            return makeError(option + ": unknown overlay '" + name + "' (" + overlayNames(commandLineOnly) + ").");
        out.push_back(o->id);
        start = end + 1;
    }
    return out;
}

bool overlayAvailable(Overlay o, const MethodInfo& m) {
    const OverlayInfo& info = overlayInfo(o);
    switch (info.needs) {
        case OverlayNeeds::Nothing: return true;
        case OverlayNeeds::DebugView: return m.hasDebugView(info.view);
        case OverlayNeeds::Field: return m.fieldViews != FieldViews::None;
        case OverlayNeeds::Selector: return m.fieldViews == FieldViews::FieldAndSelector;
    }
    return false;
}

OverlayAvailability overlaysAvailable(const MethodInfo& m) {
    OverlayAvailability a{};
    for (const auto& o : overlayCatalogue()) a[static_cast<std::size_t>(o.id)] = overlayAvailable(o.id, m);
    return a;
}

void OverlaySet::set(Overlay o, bool on) {
    const OverlayInfo& info = overlayInfo(o);
    if (on && info.group > 0)
        for (const auto& other : overlayCatalogue())
            if (other.group == info.group) on_[static_cast<std::size_t>(other.id)] = false;
    on_[static_cast<std::size_t>(o)] = on;
}

DebugView OverlaySet::debugView() const {
    for (const auto& o : overlayCatalogue())
        if (o.kind == OverlayKind::DebugView && has(o.id)) return o.view;
    return DebugView::None;
}

std::string OverlaySet::key() const {
    std::string k;
    for (bool b : on_) k += b ? '1' : '0';
    return k;
}

}  // namespace gs
