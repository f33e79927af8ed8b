// A presented image: what a window shows after Present, kept so that
// GetFrontBufferData and frame capture can read it back (there is no display
// to scan it out).
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <mutex>
#include <vector>

namespace soft9 {

struct FrameBuffer {
    // Guards everything below; Present writes while another thread may read
    // the window's image.
    std::mutex mutex;
    UINT width = 0;
    UINT height = 0;
    // width * height D3DCOLORs (A8R8G8B8), rows top to bottom, no padding.
    // Alpha is always 0xff: a window shows opaque pixels.
    std::vector<uint32_t> pixels;

    // Makes the image width x height and opaque black (the content of a window
    // nothing was presented to yet). Caller holds `mutex`. May throw bad_alloc.
    void Reset(UINT newWidth, UINT newHeight) {
        width = newWidth;
        height = newHeight;
        pixels.assign(size_t(newWidth) * newHeight, 0xff000000u);
    }
};

}  // namespace soft9
