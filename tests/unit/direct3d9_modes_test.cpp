// Display modes: GetAdapterModeCount / EnumAdapterModes / GetAdapterDisplayMode
// and their 9Ex forms, against soft9's documented list.
#include "device_test_support.h"

#include <d3d9.h>

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <utility>

namespace {

using device_test::ComPtr;

const std::pair<UINT, UINT> kSizes[] = {{640, 480},   {800, 600},  {1024, 768}, {1280, 720},  {1280, 800},
                                        {1280, 1024}, {1366, 768}, {1600, 900}, {1920, 1080}};
const D3DFORMAT kModeFormats[] = {D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_X1R5G5B5, D3DFMT_A2R10G10B10};

TEST(Direct3D9Modes, EveryModeFormatListsTheDocumentedSizes) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    for (D3DFORMAT format : kModeFormats) {
        SCOPED_TRACE(unsigned(format));
        const UINT count = d3d->GetAdapterModeCount(D3DADAPTER_DEFAULT, format);
        ASSERT_EQ(count, std::size(kSizes));
        std::set<std::pair<UINT, UINT>> seen;
        for (UINT i = 0; i < count; ++i) {
            D3DDISPLAYMODE mode;
            std::memset(&mode, 0, sizeof mode);
            ASSERT_EQ(d3d->EnumAdapterModes(D3DADAPTER_DEFAULT, format, i, &mode), D3D_OK);
            EXPECT_EQ(mode.Format, format);
            EXPECT_EQ(mode.RefreshRate, 60u);
            EXPECT_EQ(mode.Width, kSizes[i].first);
            EXPECT_EQ(mode.Height, kSizes[i].second);
            EXPECT_TRUE(seen.insert({mode.Width, mode.Height}).second);
        }
        D3DDISPLAYMODE mode;
        EXPECT_EQ(d3d->EnumAdapterModes(D3DADAPTER_DEFAULT, format, count, &mode), D3DERR_INVALIDCALL);
        EXPECT_EQ(d3d->EnumAdapterModes(D3DADAPTER_DEFAULT, format, 0xffffffffu, &mode), D3DERR_INVALIDCALL);
    }
}

TEST(Direct3D9Modes, AlphaIsIgnored) {
    // "Enumeration is limited to display modes that exactly match the format
    // (alpha is ignored)": A8R8G8B8 lists the X8R8G8B8 modes.
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    EXPECT_EQ(d3d->GetAdapterModeCount(0, D3DFMT_A8R8G8B8), d3d->GetAdapterModeCount(0, D3DFMT_X8R8G8B8));
    EXPECT_EQ(d3d->GetAdapterModeCount(0, D3DFMT_A1R5G5B5), d3d->GetAdapterModeCount(0, D3DFMT_X1R5G5B5));
    D3DDISPLAYMODE mode;
    ASSERT_EQ(d3d->EnumAdapterModes(0, D3DFMT_A8R8G8B8, 0, &mode), D3D_OK);
    EXPECT_EQ(mode.Format, D3DFMT_X8R8G8B8);
    ASSERT_EQ(d3d->EnumAdapterModes(0, D3DFMT_A1R5G5B5, 2, &mode), D3D_OK);
    EXPECT_EQ(mode.Format, D3DFMT_X1R5G5B5);
    EXPECT_EQ(mode.Width, 1024u);
}

TEST(Direct3D9Modes, OtherFormatsHaveNoModes) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    const D3DFORMAT none[] = {D3DFMT_UNKNOWN, D3DFMT_A4R4G4B4, D3DFMT_R8G8B8, D3DFMT_D24S8, D3DFMT_P8, D3DFORMAT(9999)};
    for (D3DFORMAT format : none) {
        EXPECT_EQ(d3d->GetAdapterModeCount(0, format), 0u) << unsigned(format);
        D3DDISPLAYMODE mode;
        EXPECT_EQ(d3d->EnumAdapterModes(0, format, 0, &mode), D3DERR_NOTAVAILABLE) << unsigned(format);
    }
}

TEST(Direct3D9Modes, InvalidCalls) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DDISPLAYMODE mode;
    std::memset(&mode, 0xcc, sizeof mode);
    EXPECT_EQ(d3d->GetAdapterModeCount(1, D3DFMT_X8R8G8B8), 0u);
    EXPECT_EQ(d3d->EnumAdapterModes(1, D3DFMT_X8R8G8B8, 0, &mode), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->EnumAdapterModes(0, D3DFMT_X8R8G8B8, 0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterDisplayMode(1, &mode), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterDisplayMode(d3d->GetAdapterCount(), &mode), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterDisplayMode(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(mode.Width, 0xccccccccu);
}

TEST(Direct3D9Modes, CurrentDisplayMode) {
    ComPtr<IDirect3D9> d3d = device_test::MakeD3D();
    D3DDISPLAYMODE mode;
    ASSERT_EQ(d3d->GetAdapterDisplayMode(D3DADAPTER_DEFAULT, &mode), D3D_OK);
    EXPECT_EQ(mode.Width, 1920u);
    EXPECT_EQ(mode.Height, 1080u);
    EXPECT_EQ(mode.RefreshRate, 60u);
    EXPECT_EQ(mode.Format, D3DFMT_X8R8G8B8);
    // The desktop mode is one of the enumerated modes, and windowed devices
    // can use it.
    bool listed = false;
    for (UINT i = 0; i < d3d->GetAdapterModeCount(0, mode.Format); ++i) {
        D3DDISPLAYMODE m;
        ASSERT_EQ(d3d->EnumAdapterModes(0, mode.Format, i, &m), D3D_OK);
        listed |= m.Width == mode.Width && m.Height == mode.Height && m.RefreshRate == mode.RefreshRate;
    }
    EXPECT_TRUE(listed);
    EXPECT_EQ(d3d->CheckDeviceType(0, D3DDEVTYPE_HAL, mode.Format, mode.Format, TRUE), D3D_OK);
}

D3DDISPLAYMODEFILTER Filter(D3DFORMAT format, D3DSCANLINEORDERING ordering) {
    D3DDISPLAYMODEFILTER filter;
    filter.Size = sizeof filter;
    filter.Format = format;
    filter.ScanLineOrdering = ordering;
    return filter;
}

D3DDISPLAYMODEEX EmptyModeEx() {
    D3DDISPLAYMODEEX mode;
    std::memset(&mode, 0, sizeof mode);
    mode.Size = sizeof mode;
    return mode;
}

TEST(Direct3D9ModesEx, RoundTripMatchesThePlainEnumeration) {
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    for (D3DFORMAT format : kModeFormats) {
        SCOPED_TRACE(unsigned(format));
        for (D3DSCANLINEORDERING ordering : {D3DSCANLINEORDERING_UNKNOWN, D3DSCANLINEORDERING_PROGRESSIVE}) {
            const D3DDISPLAYMODEFILTER filter = Filter(format, ordering);
            const UINT count = d3d->GetAdapterModeCountEx(0, &filter);
            ASSERT_EQ(count, d3d->GetAdapterModeCount(0, format));
            for (UINT i = 0; i < count; ++i) {
                D3DDISPLAYMODEEX ex = EmptyModeEx();
                D3DDISPLAYMODE plain;
                ASSERT_EQ(d3d->EnumAdapterModesEx(0, &filter, i, &ex), D3D_OK);
                ASSERT_EQ(d3d->EnumAdapterModes(0, format, i, &plain), D3D_OK);
                EXPECT_EQ(ex.Size, sizeof ex);
                EXPECT_EQ(ex.Width, plain.Width);
                EXPECT_EQ(ex.Height, plain.Height);
                EXPECT_EQ(ex.RefreshRate, plain.RefreshRate);
                EXPECT_EQ(ex.Format, plain.Format);
                EXPECT_EQ(ex.ScanLineOrdering, D3DSCANLINEORDERING_PROGRESSIVE);
            }
            D3DDISPLAYMODEEX ex = EmptyModeEx();
            EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, count, &ex), D3DERR_INVALIDCALL);
        }
    }
}

TEST(Direct3D9ModesEx, FilterRules) {
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    // No interlaced modes.
    D3DDISPLAYMODEFILTER filter = Filter(D3DFMT_X8R8G8B8, D3DSCANLINEORDERING_INTERLACED);
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, &filter), 0u);
    D3DDISPLAYMODEEX ex = EmptyModeEx();
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, &ex), D3DERR_INVALIDCALL);

    // A wrong Size, a bad ordering or a NULL filter count nothing.
    filter = Filter(D3DFMT_X8R8G8B8, D3DSCANLINEORDERING_PROGRESSIVE);
    filter.Size = sizeof filter - 1;
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, &filter), 0u);
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, &ex), D3DERR_INVALIDCALL);
    filter = Filter(D3DFMT_X8R8G8B8, D3DSCANLINEORDERING(7));
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, &filter), 0u);
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, &ex), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, nullptr), 0u);
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, nullptr, 0, &ex), D3DERR_INVALIDCALL);

    // Alpha ignored, unknown formats have no modes.
    filter = Filter(D3DFMT_A8R8G8B8, D3DSCANLINEORDERING_UNKNOWN);
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, &filter), 9u);
    filter = Filter(D3DFMT_A4R4G4B4, D3DSCANLINEORDERING_UNKNOWN);
    EXPECT_EQ(d3d->GetAdapterModeCountEx(0, &filter), 0u);
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, &ex), D3DERR_NOTAVAILABLE);

    // Bad adapter, NULL or unsized output.
    filter = Filter(D3DFMT_X8R8G8B8, D3DSCANLINEORDERING_UNKNOWN);
    EXPECT_EQ(d3d->GetAdapterModeCountEx(1, &filter), 0u);
    EXPECT_EQ(d3d->EnumAdapterModesEx(1, &filter, 0, &ex), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, nullptr), D3DERR_INVALIDCALL);
    ex.Size = 0;
    EXPECT_EQ(d3d->EnumAdapterModesEx(0, &filter, 0, &ex), D3DERR_INVALIDCALL);
    EXPECT_EQ(ex.Width, 0u);
}

TEST(Direct3D9ModesEx, CurrentDisplayModeEx) {
    ComPtr<IDirect3D9Ex> d3d = device_test::MakeD3DEx();
    D3DDISPLAYMODEEX ex = EmptyModeEx();
    D3DDISPLAYROTATION rotation = D3DDISPLAYROTATION(0);
    ASSERT_EQ(d3d->GetAdapterDisplayModeEx(0, &ex, &rotation), D3D_OK);
    D3DDISPLAYMODE plain;
    ASSERT_EQ(d3d->GetAdapterDisplayMode(0, &plain), D3D_OK);
    EXPECT_EQ(ex.Width, plain.Width);
    EXPECT_EQ(ex.Height, plain.Height);
    EXPECT_EQ(ex.RefreshRate, plain.RefreshRate);
    EXPECT_EQ(ex.Format, plain.Format);
    EXPECT_EQ(ex.ScanLineOrdering, D3DSCANLINEORDERING_PROGRESSIVE);
    EXPECT_EQ(rotation, D3DDISPLAYROTATION_IDENTITY);

    // Either output may be NULL.
    EXPECT_EQ(d3d->GetAdapterDisplayModeEx(0, nullptr, &rotation), D3D_OK);
    EXPECT_EQ(d3d->GetAdapterDisplayModeEx(0, &ex, nullptr), D3D_OK);
    EXPECT_EQ(d3d->GetAdapterDisplayModeEx(1, &ex, &rotation), D3DERR_INVALIDCALL);
    ex.Size = 12;
    EXPECT_EQ(d3d->GetAdapterDisplayModeEx(0, &ex, &rotation), D3DERR_INVALIDCALL);
}

}  // namespace
