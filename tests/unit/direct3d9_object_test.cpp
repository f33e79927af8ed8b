// Direct3DCreate9 / Direct3DCreate9Ex, COM identity and reference counting,
// GetAdapterCount and RegisterSoftwareDevice.
#include "device_test_support.h"

#include <d3d9.h>

#include <gtest/gtest.h>

namespace {

using device_test::ComPtr;
using device_test::RefCount;

TEST(Direct3DCreate9, AcceptsTheSdkVersionsWindowsAccepts) {
    const UINT accepted[] = {D3D_SDK_VERSION, 32, 31, 32 | 0x80000000u, 31 | 0x80000000u, D3D9b_SDK_VERSION};
    for (UINT version : accepted) {
        IDirect3D9* d3d = Direct3DCreate9(version);
        ASSERT_NE(d3d, nullptr) << std::hex << version;
        EXPECT_EQ(d3d->Release(), 0u);
    }
}

TEST(Direct3DCreate9, RefusesOtherVersions) {
    const UINT refused[] = {0, 1, 30, 33, 220, 0xDEADBEEF, 0x80000000u, 0x80000021u, 0x40000020u};
    for (UINT version : refused) EXPECT_EQ(Direct3DCreate9(version), nullptr) << std::hex << version;
}

TEST(Direct3DCreate9Ex, CreatesAnExObject) {
    IDirect3D9Ex* d3d = reinterpret_cast<IDirect3D9Ex*>(1);
    ASSERT_EQ(Direct3DCreate9Ex(D3D_SDK_VERSION, &d3d), S_OK);
    ASSERT_NE(d3d, nullptr);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Direct3DCreate9Ex, WrongVersionOrNullPointer) {
    IDirect3D9Ex* d3d = reinterpret_cast<IDirect3D9Ex*>(1);
    EXPECT_EQ(Direct3DCreate9Ex(0xDEADBEEF, &d3d), D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d, nullptr);  // NULL on failure, as documented
    EXPECT_EQ(Direct3DCreate9Ex(D3D_SDK_VERSION, nullptr), D3DERR_INVALIDCALL);
}

TEST(Direct3D9Object, ReferenceCounting) {
    IDirect3D9* d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    EXPECT_EQ(d3d->AddRef(), 2u);
    EXPECT_EQ(d3d->AddRef(), 3u);
    EXPECT_EQ(d3d->Release(), 2u);
    EXPECT_EQ(d3d->Release(), 1u);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Direct3D9Object, QueryInterfaceOfAPlainObject) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    ASSERT_TRUE(d3d);

    void* out = nullptr;
    ASSERT_EQ(d3d->QueryInterface(IID_IUnknown, &out), S_OK);
    EXPECT_EQ(out, static_cast<IUnknown*>(d3d.get()));
    EXPECT_EQ(RefCount(d3d.get()), 2u);
    static_cast<IUnknown*>(out)->Release();

    ASSERT_EQ(d3d->QueryInterface(IID_IDirect3D9, &out), S_OK);
    EXPECT_EQ(out, d3d.get());
    static_cast<IUnknown*>(out)->Release();

    // Windows: an object from Direct3DCreate9 is not an IDirect3D9Ex.
    out = reinterpret_cast<void*>(1);
    EXPECT_EQ(d3d->QueryInterface(IID_IDirect3D9Ex, &out), E_NOINTERFACE);
    EXPECT_EQ(out, nullptr);
    out = reinterpret_cast<void*>(1);
    EXPECT_EQ(d3d->QueryInterface(IID_IDirect3DDevice9, &out), E_NOINTERFACE);
    EXPECT_EQ(out, nullptr);
    EXPECT_EQ(d3d->QueryInterface(IID_IDirect3D9, nullptr), E_POINTER);
    EXPECT_EQ(RefCount(d3d.get()), 1u);
}

TEST(Direct3D9Object, QueryInterfaceOfAnExObject) {
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    ASSERT_TRUE(d3d);
    const IID* iids[] = {&IID_IUnknown, &IID_IDirect3D9, &IID_IDirect3D9Ex};
    for (const IID* iid : iids) {
        void* out = nullptr;
        ASSERT_EQ(d3d->QueryInterface(*iid, &out), S_OK);
        EXPECT_EQ(out, d3d.get());  // one object, one pointer for all three
        EXPECT_EQ(RefCount(d3d.get()), 2u);
        static_cast<IUnknown*>(out)->Release();
    }
    void* out = reinterpret_cast<void*>(1);
    EXPECT_EQ(d3d->QueryInterface(IID_IDirect3DDevice9Ex, &out), E_NOINTERFACE);
    EXPECT_EQ(out, nullptr);
}

TEST(Direct3D9Object, OneAdapter) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    EXPECT_EQ(d3d->GetAdapterCount(), 1u);
    ComPtr<IDirect3D9Ex> ex = device_test::MakeD3DEx();
    EXPECT_EQ(ex->GetAdapterCount(), 1u);
}

TEST(Direct3D9Object, RegisterSoftwareDeviceIsRefused) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    int dummy = 0;
    EXPECT_EQ(d3d->RegisterSoftwareDevice(&dummy), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->RegisterSoftwareDevice(nullptr), D3DERR_INVALIDCALL);
    // ... so the SW device type stays unavailable.
    D3DCAPS9 caps;
    EXPECT_EQ(d3d->GetDeviceCaps(0, D3DDEVTYPE_SW, &caps), D3DERR_INVALIDCALL);
}

TEST(Direct3D9Object, CMacrosReachTheSameMethods) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    EXPECT_EQ(IDirect3D9_GetAdapterCount(d3d.get()), 1u);
    EXPECT_EQ(IDirect3D9_AddRef(d3d.get()), 2u);
    EXPECT_EQ(IDirect3D9_Release(d3d.get()), 1u);
}

}  // namespace
