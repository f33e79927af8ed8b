// GetAdapterIdentifier, GetAdapterMonitor and GetAdapterLUID.
#include "device_test_support.h"

#include <soft9/soft9.h>

#include <d3d9.h>

#include <gtest/gtest.h>

#include <cstring>

namespace {

using device_test::ComPtr;

bool SameGuid(const GUID& a, const GUID& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Direct3D9Adapter, IdentifierIsSoft9s) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DADAPTER_IDENTIFIER9 id;
    std::memset(&id, 0xcc, sizeof id);
    ASSERT_EQ(d3d->GetAdapterIdentifier(D3DADAPTER_DEFAULT, 0, &id), D3D_OK);
    EXPECT_STREQ(id.Driver, "soft9.so");
    EXPECT_STREQ(id.Description, "soft9 software rasterizer");
    EXPECT_STREQ(id.DeviceName, "\\\\.\\DISPLAY1");
    EXPECT_EQ(id.VendorId, 0x50F9u);
    EXPECT_EQ(id.DeviceId, 0x0009u);
    EXPECT_EQ(id.SubSysId, 0u);
    EXPECT_EQ(id.Revision, 0u);
    EXPECT_EQ(id.WHQLLevel, 0u);

    // DriverVersion: product.version.subversion.build = major.minor.patch.0
    const DWORD version = Soft9GetVersion();
    EXPECT_EQ(DWORD(id.DriverVersion.HighPart), ((version >> 16) << 16) | ((version >> 8) & 0xff));
    EXPECT_EQ(id.DriverVersion.LowPart, (version & 0xff) << 16);

    // A well formed, non-zero GUID (RFC 9562 version 8, variant 10xx).
    GUID zero;
    std::memset(&zero, 0, sizeof zero);
    EXPECT_FALSE(SameGuid(id.DeviceIdentifier, zero));
    EXPECT_EQ(id.DeviceIdentifier.Data3 >> 12, 8);
    EXPECT_EQ(id.DeviceIdentifier.Data4[0] >> 6, 2);
}

TEST(Direct3D9Adapter, IdentifierIsStable) {
    ComPtr<IDirect3D9> a = device_test::MakeD3D();
    ComPtr<IDirect3D9Ex> b = device_test::MakeD3DEx();
    D3DADAPTER_IDENTIFIER9 first, second, third;
    ASSERT_EQ(a->GetAdapterIdentifier(0, 0, &first), D3D_OK);
    ASSERT_EQ(a->GetAdapterIdentifier(0, D3DENUM_WHQL_LEVEL, &second), D3D_OK);
    ASSERT_EQ(b->GetAdapterIdentifier(0, 0, &third), D3D_OK);
    EXPECT_TRUE(SameGuid(first.DeviceIdentifier, second.DeviceIdentifier));
    EXPECT_TRUE(SameGuid(first.DeviceIdentifier, third.DeviceIdentifier));
    EXPECT_STREQ(first.Description, third.Description);
    EXPECT_EQ(first.DriverVersion.QuadPart, third.DriverVersion.QuadPart);
}

TEST(Direct3D9Adapter, WhqlLevelFollowsTheFlagAndTheInterface) {
    D3DADAPTER_IDENTIFIER9 id;
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    ASSERT_EQ(d3d->GetAdapterIdentifier(0, D3DENUM_WHQL_LEVEL, &id), D3D_OK);
    EXPECT_EQ(id.WHQLLevel, 0u);  // soft9 is not certified

    // 9Ex on Vista and later reports 1 without checking the driver.
    ComPtr<IDirect3D9Ex> ex = device_test::MakeD3DEx();
    ASSERT_EQ(ex->GetAdapterIdentifier(0, D3DENUM_WHQL_LEVEL, &id), D3D_OK);
    EXPECT_EQ(id.WHQLLevel, 1u);
    ASSERT_EQ(ex->GetAdapterIdentifier(0, 0, &id), D3D_OK);
    EXPECT_EQ(id.WHQLLevel, 1u);
}

TEST(Direct3D9Adapter, NoDriverVersionFlag) {
    D3DADAPTER_IDENTIFIER9 id;
    ComPtr<IDirect3D9Ex> ex = device_test::MakeD3DEx();
    ASSERT_EQ(ex->GetAdapterIdentifier(0, D3DENUM_NO_DRIVERVERSION, &id), D3D_OK);
    EXPECT_EQ(id.DriverVersion.QuadPart, 0);
    EXPECT_STREQ(id.Driver, "soft9.so");

    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    ASSERT_EQ(d3d->GetAdapterIdentifier(0, D3DENUM_NO_DRIVERVERSION | D3DENUM_WHQL_LEVEL, &id), D3D_OK);
    EXPECT_EQ(id.DriverVersion.QuadPart, 0);
}

TEST(Direct3D9Adapter, IdentifierInvalidCalls) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DADAPTER_IDENTIFIER9 id;
    std::memset(&id, 0xcc, sizeof id);
    EXPECT_EQ(d3d->GetAdapterIdentifier(1, 0, &id), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterIdentifier(0xffffffffu, 0, &id), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterIdentifier(0, 0x1, &id), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterIdentifier(0, 0x80000000u, &id), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterIdentifier(0, 0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(static_cast<unsigned char>(id.Driver[0]), 0xccu);  // untouched on failure
}

TEST(Direct3D9Adapter, Monitor) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    const HMONITOR monitor = d3d->GetAdapterMonitor(D3DADAPTER_DEFAULT);
    EXPECT_NE(monitor, nullptr);
    EXPECT_EQ(d3d->GetAdapterMonitor(0), monitor);
    ComPtr<IDirect3D9Ex> ex = device_test::MakeD3DEx();
    EXPECT_EQ(ex->GetAdapterMonitor(0), monitor);
    EXPECT_EQ(d3d->GetAdapterMonitor(1), nullptr);
    EXPECT_EQ(d3d->GetAdapterMonitor(0xffffffffu), nullptr);
}

TEST(Direct3D9Adapter, Luid) {
    ComPtr<IDirect3D9Ex> ex = device_test::MakeD3DEx();
    LUID first, second;
    ASSERT_EQ(ex->GetAdapterLUID(0, &first), D3D_OK);
    ComPtr<IDirect3D9Ex> other = device_test::MakeD3DEx();
    ASSERT_EQ(other->GetAdapterLUID(0, &second), D3D_OK);
    EXPECT_EQ(first.LowPart, second.LowPart);
    EXPECT_EQ(first.HighPart, second.HighPart);
    EXPECT_NE(first.LowPart | DWORD(first.HighPart), 0u);

    EXPECT_EQ(ex->GetAdapterLUID(1, &first), D3DERR_INVALIDCALL);
    EXPECT_EQ(ex->GetAdapterLUID(0, nullptr), D3DERR_INVALIDCALL);
}

}  // namespace
