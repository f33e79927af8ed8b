// The one D3DCAPS9 set soft9 reports, for D3DDEVTYPE_HAL and D3DDEVTYPE_REF
// alike (both run the same renderer; REF only adds validation).
#pragma once

#include <d3d9.h>

namespace soft9 {

// Fills *caps for `deviceType` (HAL or REF; the caller rejects others) on
// adapter 0. The caps are the same for every display mode and every render
// target format soft9 supports, as D3D9 promises.
void FillDeviceCaps(D3DDEVTYPE deviceType, D3DCAPS9* caps);

}  // namespace soft9
