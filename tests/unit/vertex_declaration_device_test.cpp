// Vertex declarations through the device: CreateVertexDeclaration,
// GetDeclaration, Set/GetVertexDeclaration, Set/GetFVF, reference counts
// (spec partA2 A2.26-A2.31).
#include "device_test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

using namespace device_test;

constexpr BYTE kDef = D3DDECLMETHOD_DEFAULT;

ComPtr<IDirect3DVertexDeclaration9> Create(IDirect3DDevice9* device, const D3DVERTEXELEMENT9* elements) {
    IDirect3DVertexDeclaration9* decl = nullptr;
    EXPECT_EQ(device->CreateVertexDeclaration(elements, &decl), D3D_OK);
    return ComPtr<IDirect3DVertexDeclaration9>(decl);
}

std::vector<D3DVERTEXELEMENT9> Elements(IDirect3DVertexDeclaration9* decl) {
    UINT count = 0;
    EXPECT_EQ(decl->GetDeclaration(nullptr, &count), D3D_OK);
    std::vector<D3DVERTEXELEMENT9> elements(count);
    UINT again = 0;
    EXPECT_EQ(decl->GetDeclaration(elements.data(), &again), D3D_OK);
    EXPECT_EQ(again, count);
    return elements;
}

const D3DVERTEXELEMENT9 kPosColor[] = {{0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0},
                                       {0, 12, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR, 0},
                                       D3DDECL_END()};

TEST(VertexDeclarationDeviceTest, GetDeclarationRoundTripCountsTheEnd) {
    DeviceFixture f;
    auto decl = Create(f.device.get(), kPosColor);
    ASSERT_TRUE(decl);
    UINT count = 0;
    EXPECT_EQ(decl->GetDeclaration(nullptr, &count), D3D_OK);
    EXPECT_EQ(count, 3u);
    const auto elements = Elements(decl.get());
    ASSERT_EQ(elements.size(), 3u);
    EXPECT_EQ(std::memcmp(elements.data(), kPosColor, sizeof kPosColor), 0);
    EXPECT_EQ(decl->GetDeclaration(nullptr, nullptr), D3DERR_INVALIDCALL);
}

// Seed L1594: the seed's end marker is accepted and reads back as the real
// D3DDECL_END().
TEST(VertexDeclarationDeviceTest, SeedL1594EndMarkerReadsBackAsTheRealOne) {
    DeviceFixture f;
    const D3DVERTEXELEMENT9 seed[] = {{0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0}, {0xFF, 0, 0, 0, 0, 0}};
    auto decl = Create(f.device.get(), seed);
    ASSERT_TRUE(decl);
    const auto elements = Elements(decl.get());
    ASSERT_EQ(elements.size(), 2u);
    const D3DVERTEXELEMENT9 end = D3DDECL_END();
    EXPECT_EQ(std::memcmp(&elements[1], &end, sizeof end), 0);
    EXPECT_EQ(std::memcmp(&elements[0], &seed[0], sizeof seed[0]), 0);
}

TEST(VertexDeclarationDeviceTest, InvalidCreationsReturnInvalidCall) {
    DeviceFixture f;
    IDirect3DVertexDeclaration9* decl = reinterpret_cast<IDirect3DVertexDeclaration9*>(0x1);
    EXPECT_EQ(f.device->CreateVertexDeclaration(nullptr, &decl), D3DERR_INVALIDCALL);
    EXPECT_EQ(decl, nullptr);
    EXPECT_EQ(f.device->CreateVertexDeclaration(kPosColor, nullptr), D3DERR_INVALIDCALL);
    const D3DVERTEXELEMENT9 misaligned[] = {{0, 2, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 0}, D3DDECL_END()};
    decl = reinterpret_cast<IDirect3DVertexDeclaration9*>(0x1);
    EXPECT_EQ(f.device->CreateVertexDeclaration(misaligned, &decl), D3DERR_INVALIDCALL);
    EXPECT_EQ(decl, nullptr);
    const D3DVERTEXELEMENT9 duplicate[] = {{0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0},
                                           {0, 12, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0},
                                           D3DDECL_END()};
    EXPECT_EQ(f.device->CreateVertexDeclaration(duplicate, &decl), D3DERR_INVALIDCALL);
    // soft9 reports no patch or displacement caps: non-DEFAULT methods fail.
    const D3DVERTEXELEMENT9 crossUv[] = {{0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0},
                                         {0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_CROSSUV, D3DDECLUSAGE_NORMAL, 0},
                                         D3DDECL_END()};
    EXPECT_EQ(f.device->CreateVertexDeclaration(crossUv, &decl), D3DERR_INVALIDCALL);
    // Without the shared-offset cap, two elements at one offset fail.
    const D3DVERTEXELEMENT9 shared[] = {{0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITION, 0},
                                        {0, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR, 0},
                                        D3DDECL_END()};
    EXPECT_EQ(f.device->CreateVertexDeclaration(shared, &decl), D3DERR_INVALIDCALL);
}

TEST(VertexDeclarationDeviceTest, ObjectCountsAndDevice) {
    DeviceFixture f;
    const ULONG deviceRefs = RefCount(f.device.get());
    IDirect3DVertexDeclaration9* decl = nullptr;
    ASSERT_EQ(f.device->CreateVertexDeclaration(kPosColor, &decl), D3D_OK);
    // The declaration's public count carries one device reference.
    EXPECT_EQ(RefCount(f.device.get()), deviceRefs + 1);
    EXPECT_EQ(decl->AddRef(), 2u);
    EXPECT_EQ(decl->Release(), 1u);
    IDirect3DDevice9* device = nullptr;
    EXPECT_EQ(decl->GetDevice(&device), D3D_OK);
    EXPECT_EQ(device, f.device.get());
    device->Release();
    EXPECT_EQ(decl->GetDevice(nullptr), D3DERR_INVALIDCALL);
    void* object = nullptr;
    EXPECT_EQ(decl->QueryInterface(IID_IDirect3DVertexDeclaration9, &object), S_OK);
    EXPECT_EQ(object, decl);
    EXPECT_EQ(decl->Release(), 1u);
    EXPECT_EQ(decl->QueryInterface(IID_IUnknown, &object), S_OK);
    EXPECT_EQ(decl->Release(), 1u);
    EXPECT_EQ(decl->QueryInterface(IID_IDirect3DSurface9, &object), E_NOINTERFACE);
    EXPECT_EQ(object, nullptr);
    EXPECT_EQ(decl->QueryInterface(IID_IUnknown, nullptr), E_POINTER);
    EXPECT_EQ(decl->Release(), 0u);
    EXPECT_EQ(RefCount(f.device.get()), deviceRefs);
}

TEST(VertexDeclarationDeviceTest, SetKeepsTheCountGetAddsOne) {
    DeviceFixture f;
    IDirect3DVertexDeclaration9* current = reinterpret_cast<IDirect3DVertexDeclaration9*>(0x1);
    // CreateDevice leaves no declaration and FVF 0.
    EXPECT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, nullptr);
    DWORD fvf = 0xdead;
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);

    auto decl = Create(f.device.get(), kPosColor);
    EXPECT_EQ(f.device->SetVertexDeclaration(decl.get()), D3D_OK);
    EXPECT_EQ(RefCount(decl.get()), 1u);
    EXPECT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, decl.get());
    EXPECT_EQ(RefCount(decl.get()), 2u);
    current->Release();
    // A declaration with no FVF equivalent: GetFVF answers 0.
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);
    EXPECT_EQ(f.device->GetVertexDeclaration(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->GetFVF(nullptr), D3DERR_INVALIDCALL);

    EXPECT_EQ(f.device->SetVertexDeclaration(nullptr), D3D_OK);
    EXPECT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, nullptr);
}

// The device keeps a set declaration alive after the application's last
// Release, and the released declaration holds no device reference.
TEST(VertexDeclarationDeviceTest, BoundDeclarationOutlivesItsLastRelease) {
    DeviceFixture f;
    const ULONG deviceRefs = RefCount(f.device.get());
    IDirect3DVertexDeclaration9* decl = nullptr;
    ASSERT_EQ(f.device->CreateVertexDeclaration(kPosColor, &decl), D3D_OK);
    ASSERT_EQ(f.device->SetVertexDeclaration(decl), D3D_OK);
    EXPECT_EQ(decl->Release(), 0u);
    EXPECT_EQ(RefCount(f.device.get()), deviceRefs);
    IDirect3DVertexDeclaration9* current = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, decl);
    EXPECT_EQ(Elements(current).size(), 3u);
    EXPECT_EQ(RefCount(f.device.get()), deviceRefs + 1);
    EXPECT_EQ(current->Release(), 0u);
    // Replacing it lets it go (no crash, nothing leaks under sanitizers).
    EXPECT_EQ(f.device->SetFVF(D3DFVF_XYZ), D3D_OK);
}

TEST(VertexDeclarationDeviceTest, SetFvfMakesTheTableDeclaration) {
    DeviceFixture f;
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;
    ASSERT_EQ(f.device->SetFVF(fvf), D3D_OK);
    DWORD got = 0;
    EXPECT_EQ(f.device->GetFVF(&got), D3D_OK);
    EXPECT_EQ(got, fvf);
    IDirect3DVertexDeclaration9* decl = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&decl), D3D_OK);
    ASSERT_NE(decl, nullptr);
    const auto elements = Elements(decl);
    ASSERT_EQ(elements.size(), 3u);
    EXPECT_EQ(std::memcmp(elements.data(), kPosColor, sizeof kPosColor), 0);
    // The same FVF again gives the same object.
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZRHW), D3D_OK);
    ASSERT_EQ(f.device->SetFVF(fvf), D3D_OK);
    IDirect3DVertexDeclaration9* again = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&again), D3D_OK);
    EXPECT_EQ(again, decl);
    again->Release();
    decl->Release();
}

TEST(VertexDeclarationDeviceTest, FvfAndDeclarationReplaceEachOther) {
    DeviceFixture f;
    auto decl = Create(f.device.get(), kPosColor);
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL), D3D_OK);
    ASSERT_EQ(f.device->SetVertexDeclaration(decl.get()), D3D_OK);
    DWORD fvf = 0xdead;
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1), D3D_OK);
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZRHW | D3DFVF_TEX1));
    IDirect3DVertexDeclaration9* current = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_NE(current, decl.get());
    const D3DVERTEXELEMENT9 expected[] = {{0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITIONT, 0},
                                          {0, 16, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 0},
                                          D3DDECL_END()};
    const auto elements = Elements(current);
    ASSERT_EQ(elements.size(), 3u);
    EXPECT_EQ(std::memcmp(elements.data(), expected, sizeof expected), 0);
    // Setting the FVF's declaration back brings its FVF with it.
    ASSERT_EQ(f.device->SetVertexDeclaration(nullptr), D3D_OK);
    ASSERT_EQ(f.device->SetVertexDeclaration(current), D3D_OK);
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZRHW | D3DFVF_TEX1));
    current->Release();
    // SetVertexDeclaration(NULL) clears the FVF too.
    ASSERT_EQ(f.device->SetVertexDeclaration(nullptr), D3D_OK);
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);
}

TEST(VertexDeclarationDeviceTest, LonePositionDeclarationsReportTheirFvf) {
    DeviceFixture f;
    const D3DVERTEXELEMENT9 xyz[] = {{0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0}, D3DDECL_END()};
    const D3DVERTEXELEMENT9 rhw[] = {{0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITIONT, 0}, D3DDECL_END()};
    auto a = Create(f.device.get(), xyz);
    auto b = Create(f.device.get(), rhw);
    DWORD fvf = 0;
    ASSERT_EQ(f.device->SetVertexDeclaration(a.get()), D3D_OK);
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZ));
    ASSERT_EQ(f.device->SetVertexDeclaration(b.get()), D3D_OK);
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZRHW));
}

TEST(VertexDeclarationDeviceTest, SetFvfZeroAndInvalidCodesChangeNothing) {
    DeviceFixture f;
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZ | D3DFVF_TEX2), D3D_OK);
    IDirect3DVertexDeclaration9* before = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&before), D3D_OK);
    EXPECT_EQ(f.device->SetFVF(0), D3D_OK);
    EXPECT_EQ(f.device->SetFVF(D3DFVF_XYZRHW | D3DFVF_NORMAL), D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->SetFVF(D3DFVF_XYZ | D3DFVF_LASTBETA_UBYTE4), D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->SetFVF(D3DFVF_XYZ | 0x900), D3DERR_INVALIDCALL);  // nine texture sets
    DWORD fvf = 0;
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZ | D3DFVF_TEX2));
    IDirect3DVertexDeclaration9* after = nullptr;
    ASSERT_EQ(f.device->GetVertexDeclaration(&after), D3D_OK);
    EXPECT_EQ(after, before);
    after->Release();
    before->Release();
}

TEST(VertexDeclarationDeviceTest, DeclarationOfAnotherDeviceIsRefused) {
    DeviceFixture f;
    DeviceFixture g;
    auto decl = Create(g.device.get(), kPosColor);
    EXPECT_EQ(f.device->SetVertexDeclaration(decl.get()), D3DERR_INVALIDCALL);
    IDirect3DVertexDeclaration9* current = reinterpret_cast<IDirect3DVertexDeclaration9*>(0x1);
    EXPECT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, nullptr);
}

TEST(VertexDeclarationDeviceTest, ResetClearsDeclarationAndFvf) {
    DeviceFixture f;
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZ), D3D_OK);
    D3DPRESENT_PARAMETERS pp = WindowedParams(f.window.get());
    ASSERT_EQ(f.device->Reset(&pp), D3D_OK);
    DWORD fvf = 0xdead;
    EXPECT_EQ(f.device->GetFVF(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);
    IDirect3DVertexDeclaration9* current = reinterpret_cast<IDirect3DVertexDeclaration9*>(0x1);
    EXPECT_EQ(f.device->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, nullptr);
}

// A device released while the application still holds a declaration stays
// alive until that declaration goes.
TEST(VertexDeclarationDeviceTest, HeldDeclarationKeepsTheDevice) {
    DeviceFixture f;
    IDirect3DVertexDeclaration9* decl = nullptr;
    ASSERT_EQ(f.device->CreateVertexDeclaration(kPosColor, &decl), D3D_OK);
    ASSERT_EQ(f.device->SetVertexDeclaration(decl), D3D_OK);
    IDirect3DDevice9* device = f.device.release();
    EXPECT_EQ(device->Release(), 1u);  // the declaration's reference remains
    EXPECT_EQ(Elements(decl).size(), 3u);
    EXPECT_EQ(decl->Release(), 0u);    // the device goes with it
}

}  // namespace
