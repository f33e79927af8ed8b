// The ImGui side of the client test: a headless ImGui context (fixed
// display size and time step, no platform backend, no .ini file) and a
// fixed script of mouse input that moves the demo window, opens and scrolls
// it and a table inside it. Both renderers run the same script, so they get
// the same ImDrawData frame by frame.
#pragma once

#include <string>

struct ImDrawData;

namespace imgui_client {

constexpr int kDisplayWidth = 1280;
constexpr int kDisplayHeight = 800;
// The frames the script runs; the images compared are those of the last.
constexpr int kFrameCount = 48;
// The clear color of the imgui examples, (0.45, 0.55, 0.60), as bytes.
constexpr unsigned char kClearRed = 114, kClearGreen = 140, kClearBlue = 153;

// Creates the ImGui context the script drives (call before a renderer
// backend's Init); DestroyDemoContext ends it (after the backend's Shutdown).
void CreateDemoContext();
void DestroyDemoContext();

// Feeds frame `frame`'s input, runs ImGui::NewFrame, ShowDemoWindow and
// ImGui::Render, and returns the frame's draw data. Call the renderer
// backend's NewFrame first, as an application does.
ImDrawData* BuildDemoFrame(int frame);

// After the script's last frame: whether the input did what it means to
// (the demo window moved and scrolled, the table opened and scrolled);
// empty when it did, else what did not happen.
std::string CheckScriptEffects();

}  // namespace imgui_client
