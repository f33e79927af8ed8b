// The device the fuzzers share: one headless windowed device, made on the
// first input and kept for the whole run (creating one per input would
// dominate the time), with a 16x16 back buffer. Each fuzzer puts the state
// it changed back before returning, so inputs do not depend on each other.
#pragma once

#include <d3d9.h>
#include <soft9/soft9.h>

#include <cstdint>
#include <cstring>

namespace fuzz {

inline IDirect3DDevice9* SharedDevice() {
    static IDirect3DDevice9* device = [] {
        HWND window = Soft9CreateHeadlessWindow(16, 16);
        IDirect3D9* d3d = Direct3DCreate9(D3D_SDK_VERSION);
        D3DPRESENT_PARAMETERS pp;
        std::memset(&pp, 0, sizeof pp);
        pp.Windowed = TRUE;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.hDeviceWindow = window;
        pp.BackBufferFormat = D3DFMT_A8R8G8B8;
        pp.EnableAutoDepthStencil = TRUE;
        pp.AutoDepthStencilFormat = D3DFMT_D24S8;
        IDirect3DDevice9* created = nullptr;
        if (d3d) {
            d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                              &created);
            d3d->Release();  // the device keeps its own reference
        }
        return created;
    }();
    return device;
}

// Reads the input front to back; past its end every read gives zeros.
class InputReader {
public:
    InputReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    uint8_t Byte() { return offset_ < size_ ? data_[offset_++] : 0; }
    uint16_t U16() { return uint16_t(Byte() | Byte() << 8); }
    uint32_t U32() { return uint32_t(U16()) | uint32_t(U16()) << 16; }
    float Float() {
        const uint32_t bits = U32();
        float value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    size_t Remaining() const { return size_ - offset_; }
    const uint8_t* Rest() const { return data_ + offset_; }

private:
    const uint8_t* data_;
    size_t size_;
    size_t offset_ = 0;
};

// Primitive counts soft9 accepts (up to MaxPrimitiveCount, 0xFFFFF) cut
// to 1023, larger ones (refused) kept: a million primitives on a stride-0
// stream are a legal draw that takes seconds under the sanitizers (the
// first runs' timeouts), not a hang.
inline UINT CapAcceptedPrimitiveCount(UINT count) { return count <= 0xFFFFF ? count % 1024 : count; }

// A small texture of every kind the samplers take, for draws to read.
inline IDirect3DTexture9* MakeCheckerTexture(IDirect3DDevice9* device) {
    IDirect3DTexture9* texture = nullptr;
    if (FAILED(device->CreateTexture(4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture, nullptr))) return nullptr;
    D3DLOCKED_RECT locked;
    if (SUCCEEDED(texture->LockRect(0, &locked, nullptr, 0))) {
        for (int y = 0; y < 4; ++y) {
            auto* row = reinterpret_cast<uint32_t*>(static_cast<uint8_t*>(locked.pBits) + y * locked.Pitch);
            for (int x = 0; x < 4; ++x) row[x] = ((x ^ y) & 1) ? 0xffffffffu : 0xff204060u;
        }
        texture->UnlockRect(0);
    }
    return texture;
}

}  // namespace fuzz
