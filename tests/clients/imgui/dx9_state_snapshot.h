// The device state that imgui_impl_dx9's RenderDrawData changes and then
// restores with the D3DSBT_ALL state block it captures first ("Saving All
// Device States with a StateBlock": render, texture stage and sampler
// states, textures, streams, the index buffer, the viewport, the scissor
// rectangle, the transforms, the shaders; the FVF is the vertex
// declaration's). The DX9 run compares a snapshot taken before the call
// with one taken after it.
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace imgui_client {

struct DeviceStateSnapshot {
    std::vector<std::pair<std::string, uint64_t>> values;  // (what, value)
};

DeviceStateSnapshot TakeDeviceStateSnapshot(IDirect3DDevice9* device);

// The first value that differs ("D3DRS_LIGHTING: 1 before, 0 after"), or
// empty when none does.
std::string FirstDifference(const DeviceStateSnapshot& before, const DeviceStateSnapshot& after);

}  // namespace imgui_client
