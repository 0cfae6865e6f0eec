#include "inspector_script.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

namespace gs::inspector {

namespace {

std::string trim(const std::string& s) {
    auto a = s.find_first_not_of(" \t\n"), b = s.find_last_not_of(" \t\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

const std::map<std::string, int>& keyNames() {
    static const std::map<std::string, int> k = {{"enter", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE},
                                                 {"tab", GLFW_KEY_TAB},       {"f12", GLFW_KEY_F12},
                                                 {"r", GLFW_KEY_R},           {"backspace", GLFW_KEY_BACKSPACE},
                                                 {"delete", GLFW_KEY_DELETE}, {"a", GLFW_KEY_A}};
    return k;
}

}  // namespace

Result<UiScript> UiScript::parse(const std::string& text) {
    UiScript s;
    std::string cur;
    std::vector<std::string> parts;
    for (char c : text) {
        if (c == ';') parts.push_back(cur), cur.clear();
        else cur += c;
    }
    parts.push_back(cur);
    for (const auto& raw : parts) {
        std::string p = trim(raw);
        if (p.empty()) continue;
        auto sp = p.find(' ');
        Step st;
        st.op = p.substr(0, sp);
        std::string rest = sp == std::string::npos ? "" : trim(p.substr(sp + 1));
        if (st.op == "click" || st.op == "ctrlclick" || st.op == "rclick" || st.op == "move" || st.op == "type" ||
            st.op == "shot" || st.op == "key" || st.op == "wait" || st.op == "idle") {
            st.target = rest;
        } else if (st.op == "wheel" || st.op == "drag") {
            auto last = rest.rfind(' ');
            if (last == std::string::npos) return makeError("--ui-script: '" + p + "' needs a target and an amount.");
            st.target = trim(rest.substr(0, last));
            st.arg = trim(rest.substr(last + 1));
        } else {
            return makeError("--ui-script: unknown step '" + st.op + "' (click, ctrlclick, rclick, move, wheel, drag, type, key, wait, idle, shot).");
        }
        if (st.op == "key" && !keyNames().count(st.target.rfind("ctrl+", 0) == 0 ? st.target.substr(5) : st.target))
            return makeError("--ui-script: unknown key '" + st.target + "'.");
        if (st.target.empty() && st.op != "type" && st.op != "idle")
            return makeError("--ui-script: '" + p + "' needs an argument.");
        s.steps_.push_back(st);
    }
    // Widgets are known once drawn, and the view once built: start after two frames and the
    // first builds (they run off the UI thread, for a time that depends on the machine).
    if (!s.steps_.empty()) {
        s.steps_.push_front(Step{"idle", "", ""});
        s.steps_.push_front(Step{"wait", "2", ""});
    }
    return s;
}

UiScript::Where UiScript::locate(const std::string& t, const ui::UiContext& ui, float viewX, float viewY, float& x,
                                 float& y) {
    float a = 0, b = 0;
    if (t.rfind("view:", 0) == 0 && std::sscanf(t.c_str() + 5, "%f,%f", &a, &b) == 2) {
        x = viewX + a, y = viewY + b;
        return Where::Found;
    }
    char tail = 0;
    if (std::sscanf(t.c_str(), "%f,%f%c", &a, &b, &tail) == 2) {
        x = a, y = b;
        return Where::Found;
    }
    auto it = ui.items.find(t);
    if (it == ui.items.end()) return Where::Missing;
    x = 0.5f * (it->second[0] + it->second[2]);
    y = 0.5f * (it->second[1] + it->second[3]);
    // A widget scrolled out of the window, or cut by its edge (the window's padding clips what
    // can be hovered), cannot be clicked: the caller scrolls until all of it shows.
    // (ImGui 1.86 clips a window's items half its padding, 4 px here, inside its edge.)
    constexpr float kEdge = 4;
    ImVec2 d = ImGui::GetIO().DisplaySize;
    bool shown = x >= 0 && x < d.x && it->second[1] >= 0 && it->second[3] <= d.y - kEdge;
    if (!shown && y >= d.y / 2) y = std::max(y, d.y);  // below: the caller scrolls down
    return shown ? Where::Found : Where::Offscreen;
}

void UiScript::expand(const Step& s, const ui::UiContext& ui, float viewX, float viewY) {
    Input idle;
    idle.x = x_, idle.y = y_;
    if (s.op == "wait") {
        for (int i = 0, n = std::atoi(s.target.c_str()); i < std::max(1, n); ++i) queue_.push_back(idle);
        return;
    }
    if (s.op == "idle") {
        Input in = idle;
        in.idle = true;
        queue_.push_back(in);
        return;
    }
    if (s.op == "type") {
        Input in = idle;
        in.chars = s.target;
        queue_.push_back(in);
        queue_.push_back(idle);
        return;
    }
    if (s.op == "key") {
        Input in = idle;
        bool ctrl = s.target.rfind("ctrl+", 0) == 0;
        in.key = keyNames().at(ctrl ? s.target.substr(5) : s.target);
        in.ctrl = ctrl;
        queue_.push_back(in);
        queue_.push_back(idle);
        return;
    }
    if (s.op == "shot") {
        Input in = idle;
        in.shot = s.target;
        queue_.push_back(in);
        return;
    }
    float x = 0, y = 0;
    Where where = locate(s.target, ui, viewX, viewY, x, y);
    if (where == Where::Offscreen && scrolls_ < 60) {
        // Like a person would: turn the wheel over the panel until the widget shows, then retry.
        ImVec2 d = ImGui::GetIO().DisplaySize;
        Input w = idle;
        w.x = std::clamp(x, 4.0f, d.x - 4), w.y = std::clamp(y, 4.0f, d.y - 4);
        w.wheel = y >= d.y ? -1.0f : 1.0f;
        x_ = w.x, y_ = w.y;
        queue_.push_back(w);
        Input after = w;
        after.wheel = 0;
        queue_.push_back(after);
        steps_.push_front(s);
        ++scrolls_;
        return;
    }
    scrolls_ = 0;
    if (where != Where::Found) {
        error_ = "--ui-script: no widget '" + s.target + "' on screen for '" + s.op + "' (not drawn, or scrolled out of the window).";
        std::fprintf(stderr, "glyphscope: %s\n", error_.c_str());
        queue_.push_back(idle);
        return;
    }
    Input at = idle;
    at.x = x, at.y = y;
    x_ = x, y_ = y;
    queue_.push_back(at);
    if (s.op == "move") return;
    if (s.op == "wheel") {
        Input w = at;
        w.wheel = static_cast<float>(std::atof(s.arg.c_str()));
        queue_.push_back(w);
        queue_.push_back(at);
        return;
    }
    int button = s.op == "rclick" ? 1 : 0;
    bool ctrl = s.op == "ctrlclick";
    at.ctrl = ctrl;
    queue_.back() = at;
    Input down = at;
    down.down[button] = true;
    queue_.push_back(down);
    if (s.op == "drag") {
        float dx = 0, dy = 0;
        std::sscanf(s.arg.c_str(), "%f,%f", &dx, &dy);
        for (int i = 1; i <= 8; ++i) {
            Input m = down;
            m.x = x + dx * i / 8.0f, m.y = y + dy * i / 8.0f;
            queue_.push_back(m);
        }
        x_ = x + dx, y_ = y + dy;
        at.x = x_, at.y = y_;
    }
    queue_.push_back(at);
    at.ctrl = false;
    queue_.push_back(at);
}

void UiScript::apply(ImGuiIO& io, const ui::UiContext& ui, float viewX, float viewY) {
    const bool busy = ui.building;
    static_assert(GLFW_KEY_LAST < 512, "ImGui 1.86 keeps 512 key states");
    for (const auto& [name, k] : keyNames()) io.KeysDown[k] = false;
    if (queue_.empty() && !steps_.empty()) {
        Step s = steps_.front();
        steps_.pop_front();
        expand(s, ui, viewX, viewY);
    }
    Input in;
    in.x = x_, in.y = y_;
    if (!queue_.empty()) {
        in = queue_.front();
        // `idle` holds while a build runs (bounded, so a build that never ends fails the script).
        constexpr int kMaxIdleFrames = 20000;
        if (in.idle && busy && ++idleFrames_ < kMaxIdleFrames) {
            in.idle = false;
        } else {
            if (in.idle && busy) {
                error_ = "--ui-script: still building after " + std::to_string(idleFrames_) + " frames of 'idle'.";
                std::fprintf(stderr, "glyphscope: %s\n", error_.c_str());
            }
            if (in.idle) idleFrames_ = 0;
            queue_.pop_front();
        }
    }
    io.MousePos = in.x < 0 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(in.x, in.y);
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.down[b];
    io.KeyCtrl = in.ctrl;
    io.MouseWheel += in.wheel;
    for (char c : in.chars) io.AddInputCharacter(static_cast<unsigned char>(c));
    if (in.key >= 0) io.KeysDown[in.key] = true;
    if (!in.shot.empty()) shot_ = in.shot;
}

std::string UiScript::takeShot() {
    std::string s;
    std::swap(s, shot_);
    return s;
}

}  // namespace gs::inspector
