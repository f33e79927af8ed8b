// Every D3DRENDERSTATETYPE and its documented default (D3DRENDERSTATETYPE
// reference). Float states hold the bits of the float.
//
// D3DRS_ZENABLE is the one default that depends on the device: D3DZB_TRUE
// when the device has an automatic depth stencil surface, else D3DZB_FALSE;
// the table lists D3DZB_FALSE and the device corrects it.
#pragma once

#include <d3d9.h>

#include <cstddef>

namespace soft9 {

struct RenderStateDefault {
    D3DRENDERSTATETYPE state;
    DWORD value;
};

// The valid render states, in D3DRENDERSTATETYPE order.
const RenderStateDefault* RenderStateDefaults(size_t* count);

}  // namespace soft9
