// Drives the inspector's ImGui input from a script, one step at a time, for tests and for
// making screenshots without a person: input is set after the backend's NewFrame, so ImGui
// sees it as if it came from the mouse and keyboard. Widgets are found by the ids panels mark.
//
// Steps, separated by ';':  click ID | ctrlclick ID | rclick ID | move ID | wheel ID N |
//   drag ID DX,DY | type TEXT | key [ctrl+]enter|escape|tab|f12|r|a|backspace | wait N | idle | shot FILE
// where `idle` waits until no pane is building (builds run off the UI thread, so a change is
// drawn after a number of frames that depends on the machine);
// ID is a marked widget id, "view:X,Y" (pane-1 px) or "X,Y" (window px). A widget
// scrolled out of the window is brought in with the mouse wheel first.
#pragma once
#include <deque>
#include <string>

#include "result.h"
#include "ui_context.h"

struct ImGuiIO;

namespace gs::inspector {

class UiScript {
public:
    static Result<UiScript> parse(const std::string& text);
    bool active() const { return !steps_.empty() || !queue_.empty(); }
    bool done() const { return steps_.empty() && queue_.empty(); }
    /// Sets this frame's input; `viewX/viewY` is pane 1's top-left in window px (an `idle`
    /// step waits while ui.building).
    void apply(ImGuiIO& io, const ui::UiContext& ui, float viewX, float viewY);
    /// A `shot FILE` step reached this frame (empty otherwise); the app saves the window.
    std::string takeShot();
    /// The last step that failed (an id no panel marked), or "".
    const std::string& error() const { return error_; }

private:
    struct Step {
        std::string op, target, arg;
    };
    struct Input {
        float x = -1, y = -1;
        bool down[3] = {false, false, false};
        bool ctrl = false;
        float wheel = 0;
        std::string chars;
        int key = -1;
        std::string shot;
        bool idle = false;  // held until the app is not busy
    };
    enum class Where { Found, Offscreen, Missing };
    void expand(const Step& s, const ui::UiContext& ui, float viewX, float viewY);
    Where locate(const std::string& target, const ui::UiContext& ui, float viewX, float viewY, float& x, float& y);

    std::deque<Step> steps_;
    std::deque<Input> queue_;  // per-frame input of the step being played
    float x_ = -1, y_ = -1;
    std::string shot_, error_;
    int scrolls_ = 0;  // wheel turns spent looking for the current step's widget
    int idleFrames_ = 0;  // frames the current `idle` step has waited
};

}  // namespace gs::inspector
