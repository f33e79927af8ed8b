// Helpers for the IDirect3D9 tests: owning pointers for the Direct3D objects.
#pragma once

#include <d3d9.h>

#include <gtest/gtest.h>

#include <memory>

namespace soft9_test {

struct ComRelease {
    void operator()(IUnknown* object) const {
        if (object) object->Release();
    }
};

template <typename T>
using ComPtr = std::unique_ptr<T, ComRelease>;

inline ComPtr<IDirect3D9> MakeD3D9() { return ComPtr<IDirect3D9>(Direct3DCreate9(D3D_SDK_VERSION)); }

inline ComPtr<IDirect3D9Ex> MakeD3D9Ex() {
    IDirect3D9Ex* d3d = nullptr;
    EXPECT_EQ(Direct3DCreate9Ex(D3D_SDK_VERSION, &d3d), S_OK);
    return ComPtr<IDirect3D9Ex>(d3d);
}

// The reference count, read without changing it.
inline ULONG RefCount(IUnknown* object) {
    object->AddRef();
    return object->Release();
}

}  // namespace soft9_test
