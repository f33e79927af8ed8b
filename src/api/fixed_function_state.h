// The device's fixed-function and stream state: transforms, material,
// lights, clip planes, clip status, stream sources and frequencies, indices
// (issue 4). Owned by Device (member fixedFunction_); Reset() restores what
// CreateDevice and Device::Reset leave.
#pragma once

namespace soft9 {

struct FixedFunctionState {
    void Reset() {}
};

}  // namespace soft9
