// IEEE 754 binary16 <-> binary32 conversion (D3DFMT_R16F and friends), round
// to nearest even as D3D9's float16 formats and D3DXFloat32To16Array do.
#pragma once

#include <cstdint>

namespace soft9 {

uint16_t FloatToHalf(float value);
float HalfToFloat(uint16_t half);

}  // namespace soft9
