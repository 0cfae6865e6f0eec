// The overlay catalogue: one row per overlay — its name (the `--overlay` word, the saved
// state's key, the panel's id), its kind (a renderer debug view, a CPU composite over the
// image, or inspector-only), whether `render --overlay` has it, and what the method must have.
// Parsing, naming, persistence, copy-as-command and the inspector's redraw key iterate the
// rows; each overlay's drawing stays with its code (app/commands/images/overlays.cpp, app/inspector/inspector_overlays.cpp).
// A new overlay is an enumerator, its row and its drawing code.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "method_table.h"
#include "result.h"

namespace gs {

/// Catalogue order; Count last.
enum class Overlay { Regions, Cost, Bands, Error, Points, Corners, Wireframe, Field, Selector, Count };
constexpr std::size_t kOverlayCount = static_cast<std::size_t>(Overlay::Count);

enum class OverlayKind {
    DebugView,     // the renderer draws it instead of its image (DrawParams::debug)
    Composite,     // computed on the CPU over the method's image
    InspectorOnly  // a CPU composite with no command-line form
};

/// What a method's row must have for the overlay to show anything.
enum class OverlayNeeds { Nothing, DebugView, Field, Selector };

struct OverlayInfo {
    Overlay id;
    std::string name;                   // e.g. "error"
    OverlayKind kind;
    DebugView view = DebugView::None;   // kind DebugView: the renderer's output
    OverlayNeeds needs = OverlayNeeds::Nothing;
    int group = 0;                      // > 0: at most one overlay of the group is on
    std::string label;                  // the inspector's checkbox
    std::string tooltip;                // "" = none

    /// `render --overlay` draws it (and copy-as-command writes it).
    bool commandLine() const { return kind != OverlayKind::InspectorOnly; }
};

const std::vector<OverlayInfo>& overlayCatalogue();
const OverlayInfo& overlayInfo(Overlay o);
const OverlayInfo* findOverlay(const std::string& name);

/// "a, b, c": the names of the rows (with `commandLineOnly`, of those `render` has).
std::string overlayNames(bool commandLineOnly);
/// A comma list of names, in the order given; the error names `option` and lists the known ones.
Result<std::vector<Overlay>> parseOverlayList(const std::string& option, const std::string& list, bool commandLineOnly);

/// Whether method `m` has what overlay `o` needs (its debug view, a field, a selector).
bool overlayAvailable(Overlay o, const MethodInfo& m);
/// overlayAvailable of every row, by Overlay.
using OverlayAvailability = std::array<bool, kOverlayCount>;
OverlayAvailability overlaysAvailable(const MethodInfo& m);

/// Which overlays are on: at most one of each group (the debug views; field or selector).
class OverlaySet {
public:
    bool has(Overlay o) const { return on_[static_cast<std::size_t>(o)]; }
    /// Switching one on switches the others of its group off.
    void set(Overlay o, bool on);
    /// The debug view that is on, or None.
    DebugView debugView() const;
    /// One character per row, '0' or '1': what a redraw key needs of the overlays.
    std::string key() const;
    bool operator==(const OverlaySet&) const = default;

private:
    std::array<bool, kOverlayCount> on_{};
};

}  // namespace gs
