// Headless windows (soft9/soft9.h): a client size and a presented image, no
// display. Soft9CreateHeadlessWindow returns the address of a registered
// HeadlessWindow as the HWND; every use looks the handle up in the registry
// first, so a stale or foreign handle is recognised, never dereferenced.
#pragma once

#include "wsi/frame_buffer.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

class HeadlessWindow {
public:
    HeadlessWindow(UINT width, UINT height);
    UINT Width() const { return width_; }
    UINT Height() const { return height_; }
    // The image last presented to the window (client-area sized).
    FrameBuffer& Frame() { return frame_; }

private:
    const UINT width_;
    const UINT height_;
    FrameBuffer frame_;
};

// NULL when width or height is 0 or memory is short.
HWND CreateHeadlessWindow(UINT width, UINT height);
// Ignores NULL and handles that are not registered headless windows.
void DestroyHeadlessWindow(HWND window);
// The window behind `handle`, or nullptr. The shared pointer keeps the
// window's memory valid for a present that races with its destruction.
std::shared_ptr<HeadlessWindow> FindHeadlessWindow(HWND handle);

}  // namespace soft9
