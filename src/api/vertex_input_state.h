// The device's vertex input state: the current vertex declaration and FVF
// (issue 4). Owned by Device (member vertexInput_); Reset() restores what
// CreateDevice and Device::Reset leave.
#pragma once

namespace soft9 {

struct VertexInputState {
    void Reset() {}
};

}  // namespace soft9
