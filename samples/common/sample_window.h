// The one non-D3D9 piece of a sample: a window to render into and a way to
// keep the final frame. With soft9 the window is headless and the frame is
// written to a PNG file; on Windows it is an ordinary Win32 window and the
// frame is shown on screen (the PNG path is ignored there).
#pragma once

#include <d3d9.h>

namespace sample {

HWND CreateSampleWindow(unsigned width, unsigned height, const char* title);
void DestroySampleWindow(HWND window);
// Writes the device's current back buffer to `path` (before Present).
bool SaveBackBuffer(IDirect3DDevice9* device, const char* path);

}  // namespace sample
