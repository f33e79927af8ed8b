#include "wsi/window.h"

#include "wsi/headless_window.h"

namespace soft9 {

bool GetWindowClientSize(HWND window, UINT* width, UINT* height) {
    const std::shared_ptr<HeadlessWindow> headless = FindHeadlessWindow(window);
    if (!headless) return false;
    if (width) *width = headless->Width();
    if (height) *height = headless->Height();
    return true;
}

}  // namespace soft9
