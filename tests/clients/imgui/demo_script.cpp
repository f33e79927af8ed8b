#include "demo_script.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cfloat>
#include <cstring>

namespace imgui_client {
namespace {

constexpr float kDeltaTime = 1.0f / 60.0f;

// One frame's mouse state, as a platform backend would report it.
struct MouseInput {
    float x, y;   // -FLT_MAX: no mouse over the display
    bool left;    // the left button is down
    float wheel;  // vertical wheel notches this frame (positive: up)
};

// The script, in steps: from frame `first` to frame `last` the mouse goes
// from `from` to `to` (reaching it at `last`) with the left button held as
// `left` says and `wheel` notches each frame. Frames between steps have the
// mouse where the last step left it, button up.
struct ScriptStep {
    int first, last;
    ImVec2 from, to;
    bool left;
    float wheel;
};

// Positions are those of ImGui 1.86's default layout at 1280x800 (the demo
// window appears at (650, 20), 550x680, with 13-pixel ProggyClean text).
const ScriptStep kScript[] = {
    // Frames 0-2: no mouse; the demo window appears and settles.
    // Drag the window by its title bar 400 pixels left, 20 down, to (250, 40).
    {3, 3, {900, 29}, {900, 29}, false, 0},
    {4, 4, {900, 29}, {900, 29}, true, 0},
    {5, 10, {900, 29}, {500, 49}, true, 0},
    {11, 11, {500, 49}, {500, 49}, false, 0},
    // Click the "Tables & Columns" header (now at y 254).
    {12, 12, {340, 254}, {340, 254}, false, 0},
    {13, 13, {340, 254}, {340, 254}, true, 0},
    {14, 14, {340, 254}, {340, 254}, false, 0},
    // Click its "Vertical scrolling, with clipping" tree node (at y 437).
    {15, 16, {340, 254}, {300, 437}, false, 0},
    {17, 17, {300, 437}, {300, 437}, true, 0},
    {18, 18, {300, 437}, {300, 437}, false, 0},
    // Scroll the table that opened two notches down.
    {19, 20, {300, 437}, {600, 600}, false, 0},
    {21, 22, {600, 600}, {600, 600}, false, -1},
    // Scroll the demo window two notches down (the mouse below the table).
    {23, 24, {600, 600}, {600, 690}, false, 0},
    {25, 26, {600, 690}, {600, 690}, false, -1},
    // Scroll the table, which moved up, one more notch.
    {27, 28, {600, 690}, {500, 450}, false, 0},
    {29, 29, {500, 450}, {500, 450}, false, -1},
    // Then the mouse rests there to the last frame.
};

MouseInput ScriptedMouse(int frame) {
    MouseInput input = {-FLT_MAX, -FLT_MAX, false, 0.0f};
    for (const ScriptStep& step : kScript) {
        if (frame < step.first) break;
        const float t = frame >= step.last ? 1.0f : float(frame - step.first + 1) / float(step.last - step.first + 1);
        input.x = step.from.x + (step.to.x - step.from.x) * t;
        input.y = step.from.y + (step.to.y - step.from.y) * t;
        const bool inside = frame <= step.last;
        input.left = inside && step.left;
        input.wheel = inside ? step.wheel : 0.0f;
    }
    return input;
}

}  // namespace

void CreateDemoContext() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no saved window positions: every run starts the same
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(float(kDisplayWidth), float(kDisplayHeight));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    ImGui::StyleColorsDark();
}

void DestroyDemoContext() { ImGui::DestroyContext(); }

ImDrawData* BuildDemoFrame(int frame) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = kDeltaTime;
    const MouseInput mouse = ScriptedMouse(frame);
    io.MousePos = ImVec2(mouse.x, mouse.y);
    std::memset(io.MouseDown, 0, sizeof(io.MouseDown));
    io.MouseDown[0] = mouse.left;
    io.MouseWheel = mouse.wheel;
    ImGui::NewFrame();
    ImGui::ShowDemoWindow();
    ImGui::Render();
    return ImGui::GetDrawData();
}

std::string CheckScriptEffects() {
    const ImGuiWindow* demo = ImGui::FindWindowByName("Dear ImGui Demo");
    if (!demo) return "did not show the demo window";
    if (demo->Pos.x != 250.0f || demo->Pos.y != 40.0f) return "did not move the demo window to (250, 40)";
    if (demo->Scroll.y <= 0.0f) return "did not scroll the demo window";
    // The scrolling table is a child window of the demo window.
    const ImGuiContext& context = *ImGui::GetCurrentContext();
    for (const ImGuiWindow* window : context.Windows) {
        if (window->ParentWindow == demo && std::strstr(window->Name, "table_scrolly") && window->Active)
            return window->Scroll.y > 0.0f ? "" : "did not scroll the table";
    }
    return "did not open the scrolling table";
}

}  // namespace imgui_client
