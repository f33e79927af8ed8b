// Filling rectangles of a surface with one pixel value: the work behind
// IDirect3DDevice9::Clear (and later ColorFill). API-independent: the caller
// has already encoded the color or depth/stencil value in the surface's
// format and clipped the rectangles.
#pragma once

#include <cstddef>
#include <cstdint>

namespace soft9 {

// The memory of a surface with 1x1 pixel blocks.
struct ClearTarget {
    uint8_t* data;
    size_t pitch;            // bytes from one row to the next
    unsigned width, height;  // in pixels
    unsigned bytesPerPixel;  // 1..16
};

// A non-empty rectangle inside the target, right/bottom exclusive.
struct ClearRect {
    unsigned left, top, right, bottom;
};

// Writes the bytesPerPixel bytes at `pixel` into every pixel of every rect.
// Large fills are split into row bands run on the worker pool.
void FillRects(const ClearTarget& target, const ClearRect* rects, size_t count, const void* pixel);

// Read-modify-write fill for pixels of 1, 2, 4 or 8 bytes (little-endian):
// pixel = (pixel & ~mask) | (value & mask). Clear(ZBUFFER) alone uses it to
// keep the stencil bits of a depth/stencil surface, and the other way round.
void FillRectsMasked(const ClearTarget& target, const ClearRect* rects, size_t count, uint64_t value,
                     uint64_t mask);

}  // namespace soft9
