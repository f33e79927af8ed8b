// Window handles as soft9 sees them.
//
// An HWND is opaque to soft9: it is never dereferenced blindly. Today the
// only windows soft9 knows are headless windows (soft9/soft9.h,
// Soft9CreateHeadlessWindow), found in a registry; SDL windows join in
// issue 7. Anything else is an unknown window: a device may still present
// "to" it (the frames stay in the swap chain), but its size is unknown.
#pragma once

#include <d3d9.h>

namespace soft9 {

// The client area of `window` in pixels. False for NULL and unknown handles.
bool GetWindowClientSize(HWND window, UINT* width, UINT* height);

}  // namespace soft9
