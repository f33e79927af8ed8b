// One run of the demo script through one renderer: the frames it captures
// and how long they took.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "image_compare.h"

namespace imgui_client {

struct RunOptions {
    std::vector<int> captureFrames;  // frames whose image is read back (ascending)
    // DX9 only: make the device lost (Soft9SimulateDeviceLoss) after this
    // frame's Present; the run then recovers as imgui's DX9 example does.
    int loseDeviceAfterFrame = -1;
};

struct RunResult {
    std::string error;                 // empty when the run succeeded
    std::string renderer;              // e.g. "soft9" or GL_RENDERER
    std::vector<Image> captures;       // one per RunOptions::captureFrames
    double renderMsPerFrame = 0;       // clear, RenderDrawData, present/finish
    double imguiMsPerFrame = 0;        // NewFrame, ShowDemoWindow, Render
    std::string scriptCheck;           // CheckScriptEffects() after the last frame
    std::vector<std::string> notes;    // what happened on the way (device loss)
    int resetFrame = -1;               // DX9: the frame after whose Present the device was reset
};

// The two renderers (dx9_run.cpp, gl2_run.cpp). Each runs in a process of
// its own (RunInChildProcess): imgui_demo.cpp keeps widget state in
// function statics, so each run must start from a fresh copy of them.
RunResult RunDx9OnSoft9(const RunOptions& options);
RunResult RunGl2OnMesa(const RunOptions& options);

// Forks, runs `run` in the child and returns its result (an error result
// when the child crashed).
RunResult RunInChildProcess(const std::function<RunResult()>& run);

// Milliseconds on a monotonic clock.
double NowMs();

}  // namespace imgui_client
