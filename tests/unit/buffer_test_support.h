// Helpers for the vertex and index buffer tests: buffers made through the
// public API, owned by ComPtr.
#pragma once

#include "device_test_support.h"

#include <d3d9.h>

#include <gtest/gtest.h>

namespace buffer_test {

using device_test::ComPtr;

inline ComPtr<IDirect3DVertexBuffer9> MakeVertexBuffer(IDirect3DDevice9* device, UINT length, DWORD usage = 0,
                                                       DWORD fvf = 0, D3DPOOL pool = D3DPOOL_MANAGED) {
    IDirect3DVertexBuffer9* buffer = nullptr;
    EXPECT_EQ(device->CreateVertexBuffer(length, usage, fvf, pool, &buffer, nullptr), D3D_OK);
    return ComPtr<IDirect3DVertexBuffer9>(buffer);
}

inline ComPtr<IDirect3DIndexBuffer9> MakeIndexBuffer(IDirect3DDevice9* device, UINT length, DWORD usage = 0,
                                                     D3DFORMAT format = D3DFMT_INDEX16,
                                                     D3DPOOL pool = D3DPOOL_MANAGED) {
    IDirect3DIndexBuffer9* buffer = nullptr;
    EXPECT_EQ(device->CreateIndexBuffer(length, usage, format, pool, &buffer, nullptr), D3D_OK);
    return ComPtr<IDirect3DIndexBuffer9>(buffer);
}

// The return code of CreateVertexBuffer, checking that a failure leaves
// *ppVertexBuffer NULL.
inline HRESULT TryCreateVertexBuffer(IDirect3DDevice9* device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool,
                                     HANDLE* shared = nullptr) {
    IDirect3DVertexBuffer9* buffer = reinterpret_cast<IDirect3DVertexBuffer9*>(0x1);
    const HRESULT hr = device->CreateVertexBuffer(length, usage, fvf, pool, &buffer, shared);
    if (SUCCEEDED(hr)) {
        EXPECT_NE(buffer, nullptr);
        if (buffer) buffer->Release();
    } else {
        EXPECT_EQ(buffer, nullptr);
    }
    return hr;
}

inline HRESULT TryCreateIndexBuffer(IDirect3DDevice9* device, UINT length, DWORD usage, D3DFORMAT format,
                                    D3DPOOL pool, HANDLE* shared = nullptr) {
    IDirect3DIndexBuffer9* buffer = reinterpret_cast<IDirect3DIndexBuffer9*>(0x1);
    const HRESULT hr = device->CreateIndexBuffer(length, usage, format, pool, &buffer, shared);
    if (SUCCEEDED(hr)) {
        EXPECT_NE(buffer, nullptr);
        if (buffer) buffer->Release();
    } else {
        EXPECT_EQ(buffer, nullptr);
    }
    return hr;
}

}  // namespace buffer_test
