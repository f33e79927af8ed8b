// Writes images to PNG files with libpng (for Soft9SaveSurfacePNG and frame
// capture). soft9 only writes PNG: reading images is D3DX's business
// (issue 7).
#pragma once

#include <d3d9.h>

#include <cstddef>
#include <cstdint>

namespace soft9 {

// Writes width x height D3DCOLOR pixels (A8R8G8B8; row r starts at
// pixels + r * stride) as an 8-bit RGBA PNG. False when the file cannot be
// created or written (the partial file is removed).
bool WritePngFile(const char* path, UINT width, UINT height, const uint32_t* pixels, size_t stride);

}  // namespace soft9
