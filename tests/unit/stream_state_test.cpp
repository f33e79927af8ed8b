// SetStreamSource/GetStreamSource, SetStreamSourceFreq/GetStreamSourceFreq
// and SetIndices/GetIndices: defaults, round trips, reference counting of
// bound buffers, and every invalid call of the D3D9 reference (partB1).
// Limits come from the device's own caps (MaxStreams, D3DDEVCAPS2_STREAMOFFSET,
// MaxStreamStride), so the tests hold as issue 4 raises them.
#include "buffer_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;
using namespace buffer_test;

class StreamStateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
};

TEST_F(StreamStateTest, StreamsStartUnboundWithFrequencyOne) {
    const UINT streams = f.Caps().MaxStreams;
    ASSERT_GE(streams, 1u);
    for (UINT s = 0; s < streams; ++s) {
        IDirect3DVertexBuffer9* vb = reinterpret_cast<IDirect3DVertexBuffer9*>(1);
        UINT offset = 77, stride = 77, freq = 77;
        ASSERT_EQ(device->GetStreamSource(s, &vb, &offset, &stride), D3D_OK);
        EXPECT_EQ(vb, nullptr);
        EXPECT_EQ(offset, 0u);
        EXPECT_EQ(stride, 0u);
        ASSERT_EQ(device->GetStreamSourceFreq(s, &freq), D3D_OK);
        EXPECT_EQ(freq, 1u);
    }
    IDirect3DIndexBuffer9* ib = reinterpret_cast<IDirect3DIndexBuffer9*>(1);
    ASSERT_EQ(device->GetIndices(&ib), D3D_OK);
    EXPECT_EQ(ib, nullptr);
}

// T-B1.19.d: GetStreamSource returns what SetStreamSource set, with a reference.
TEST_F(StreamStateTest, SetStreamSourceRoundTripsAndAddsAReference) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 28 * 4);
    ASSERT_TRUE(vb);
    EXPECT_EQ(RefCount(vb.get()), 1u);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, 28), D3D_OK);
    EXPECT_EQ(RefCount(vb.get()), 1u);  // the binding is an internal hold
    IDirect3DVertexBuffer9* got = nullptr;
    UINT offset = 5, stride = 0;
    ASSERT_EQ(device->GetStreamSource(0, &got, &offset, &stride), D3D_OK);
    EXPECT_EQ(got, vb.get());
    EXPECT_EQ(offset, 0u);
    EXPECT_EQ(stride, 28u);
    EXPECT_EQ(RefCount(vb.get()), 2u);
    got->Release();
    // NULL unbinds.
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0, 0), D3D_OK);
    ASSERT_EQ(device->GetStreamSource(0, &got, &offset, &stride), D3D_OK);
    EXPECT_EQ(got, nullptr);
    EXPECT_EQ(stride, 0u);
}

TEST_F(StreamStateTest, BoundBufferOutlivesTheApplicationsReference) {
    IDirect3DVertexBuffer9* raw = nullptr;
    ASSERT_EQ(device->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &raw, nullptr), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, raw, 0, 16), D3D_OK);
    EXPECT_EQ(raw->Release(), 0u);
    IDirect3DVertexBuffer9* got = nullptr;
    UINT offset = 0, stride = 0;
    ASSERT_EQ(device->GetStreamSource(0, &got, &offset, &stride), D3D_OK);
    ASSERT_EQ(got, raw);  // still alive: the device held it
    D3DVERTEXBUFFER_DESC desc;
    ASSERT_EQ(got->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Size, 64u);
    EXPECT_EQ(got->Release(), 0u);
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0, 0), D3D_OK);  // drops the last hold
}

// The device releases its holds when it goes away: a DEFAULT-pool buffer
// and an index buffer the application already released are freed then.
TEST(StreamStateLifetimeTest, DeviceReleaseFreesBuffersOnlyItStillHeld) {
    DeviceFixture f;
    IDirect3DVertexBuffer9* vb = nullptr;
    IDirect3DIndexBuffer9* ib = nullptr;
    ASSERT_EQ(f.device->CreateVertexBuffer(64, D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(f.device->CreateIndexBuffer(12, 0, D3DFMT_INDEX32, D3DPOOL_DEFAULT, &ib, nullptr), D3D_OK);
    ASSERT_EQ(f.device->SetStreamSource(0, vb, 0, 16), D3D_OK);
    ASSERT_EQ(f.device->SetIndices(ib), D3D_OK);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(RefCount(f.device.get()), 1u);  // bound buffers carry no device reference
    f.device.reset();
}

TEST_F(StreamStateTest, InvalidStreamSourceCallsChangeNothing) {
    const D3DCAPS9 caps = f.Caps();
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 256);
    ComPtr<IDirect3DVertexBuffer9> other = MakeVertexBuffer(device, 256);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, 16), D3D_OK);
    // Stream numbers at and past MaxStreams (16 is past D3D9's maximum).
    for (UINT s : {caps.MaxStreams, 16u, 17u, 0xFFFFFFFFu}) {
        EXPECT_EQ(device->SetStreamSource(s, other.get(), 0, 28), D3DERR_INVALIDCALL) << s;
        EXPECT_EQ(device->SetStreamSource(s, nullptr, 0, 0), D3DERR_INVALIDCALL) << s;
        IDirect3DVertexBuffer9* got = reinterpret_cast<IDirect3DVertexBuffer9*>(1);
        UINT offset, stride;
        EXPECT_EQ(device->GetStreamSource(s, &got, &offset, &stride), D3DERR_INVALIDCALL) << s;
        EXPECT_EQ(got, nullptr);
    }
    // Non-zero offsets need D3DDEVCAPS2_STREAMOFFSET.
    const HRESULT offsetResult = device->SetStreamSource(0, other.get(), 4, 16);
    if (caps.DevCaps2 & D3DDEVCAPS2_STREAMOFFSET) {
        EXPECT_EQ(offsetResult, D3D_OK);
        ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, 16), D3D_OK);
    } else {
        EXPECT_EQ(offsetResult, D3DERR_INVALIDCALL);
    }
    if (caps.MaxStreamStride != 0) {
        EXPECT_EQ(device->SetStreamSource(0, other.get(), 0, caps.MaxStreamStride + 1), D3DERR_INVALIDCALL);
    }
    // A pointer that is no soft9 vertex buffer: an index buffer posing as one.
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64);
    EXPECT_EQ(device->SetStreamSource(0, reinterpret_cast<IDirect3DVertexBuffer9*>(ib.get()), 0, 16),
              D3DERR_INVALIDCALL);
    // Missing out-pointers.
    IDirect3DVertexBuffer9* got = nullptr;
    UINT offset = 0, stride = 0;
    EXPECT_EQ(device->GetStreamSource(0, nullptr, &offset, &stride), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->GetStreamSource(0, &got, nullptr, &stride), D3DERR_INVALIDCALL);
    EXPECT_EQ(got, nullptr);
    EXPECT_EQ(device->GetStreamSource(0, &got, &offset, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(got, nullptr);
    // Stream 0 is still (vb, 0, 16).
    ASSERT_EQ(device->GetStreamSource(0, &got, &offset, &stride), D3D_OK);
    EXPECT_EQ(got, vb.get());
    EXPECT_EQ(offset, 0u);
    EXPECT_EQ(stride, 16u);
    got->Release();
    EXPECT_EQ(RefCount(other.get()), 1u);
}

TEST_F(StreamStateTest, BufferOfAnotherDeviceIsRefused) {
    DeviceFixture second;
    ComPtr<IDirect3DVertexBuffer9> foreignVb = MakeVertexBuffer(second.device.get(), 64);
    ComPtr<IDirect3DIndexBuffer9> foreignIb = MakeIndexBuffer(second.device.get(), 64);
    EXPECT_EQ(device->SetStreamSource(0, foreignVb.get(), 0, 16), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetIndices(foreignIb.get()), D3DERR_INVALIDCALL);
    IDirect3DIndexBuffer9* ib = nullptr;
    ASSERT_EQ(device->GetIndices(&ib), D3D_OK);
    EXPECT_EQ(ib, nullptr);
}

// "Efficiently Drawing Multiple Instances of Geometry".
TEST_F(StreamStateTest, StreamSourceFreqInstancingRules) {
    const UINT streams = f.Caps().MaxStreams;
    // Stream 0: the geometry, INDEXEDDATA | instance count.
    ASSERT_EQ(device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | 10u), D3D_OK);
    UINT freq = 0;
    ASSERT_EQ(device->GetStreamSourceFreq(0, &freq), D3D_OK);
    EXPECT_EQ(freq, D3DSTREAMSOURCE_INDEXEDDATA | 10u);
    // INSTANCEDATA on stream 0 is refused.
    EXPECT_EQ(device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INSTANCEDATA | 1u), D3DERR_INVALIDCALL);
    // Both flags at once, and a count or divider of 0.
    EXPECT_EQ(device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA | 1u),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetStreamSourceFreq(0, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->GetStreamSourceFreq(0, &freq), D3D_OK);
    EXPECT_EQ(freq, D3DSTREAMSOURCE_INDEXEDDATA | 10u);
    // Plain frequencies, and back to the default.
    ASSERT_EQ(device->SetStreamSourceFreq(0, 3), D3D_OK);
    ASSERT_EQ(device->GetStreamSourceFreq(0, &freq), D3D_OK);
    EXPECT_EQ(freq, 3u);
    ASSERT_EQ(device->SetStreamSourceFreq(0, 1), D3D_OK);
    if (streams > 1) {
        ASSERT_EQ(device->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | 1u), D3D_OK);
        ASSERT_EQ(device->GetStreamSourceFreq(1, &freq), D3D_OK);
        EXPECT_EQ(freq, D3DSTREAMSOURCE_INSTANCEDATA | 1u);
        EXPECT_EQ(device->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA), D3DERR_INVALIDCALL);
    }
    for (UINT s : {streams, 16u, 0xFFFFFFFFu}) {
        EXPECT_EQ(device->SetStreamSourceFreq(s, 1), D3DERR_INVALIDCALL) << s;
        EXPECT_EQ(device->GetStreamSourceFreq(s, &freq), D3DERR_INVALIDCALL) << s;
    }
    EXPECT_EQ(device->GetStreamSourceFreq(0, nullptr), D3DERR_INVALIDCALL);
}

TEST_F(StreamStateTest, SetIndicesRoundTripsHoldsAndUnbinds) {
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 12);
    ASSERT_TRUE(ib);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    EXPECT_EQ(RefCount(ib.get()), 1u);
    IDirect3DIndexBuffer9* got = nullptr;
    ASSERT_EQ(device->GetIndices(&got), D3D_OK);
    EXPECT_EQ(got, ib.get());
    EXPECT_EQ(RefCount(ib.get()), 2u);
    got->Release();
    // A vertex buffer posing as an index buffer is refused; the binding stays.
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64);
    EXPECT_EQ(device->SetIndices(reinterpret_cast<IDirect3DIndexBuffer9*>(vb.get())), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->GetIndices(&got), D3D_OK);
    EXPECT_EQ(got, ib.get());
    got->Release();
    EXPECT_EQ(device->GetIndices(nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->SetIndices(nullptr), D3D_OK);
    ASSERT_EQ(device->GetIndices(&got), D3D_OK);
    EXPECT_EQ(got, nullptr);
}

TEST_F(StreamStateTest, ResetUnbindsStreamsAndIndices) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64);
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 12);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, 16), D3D_OK);
    ASSERT_EQ(device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | 4u), D3D_OK);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    ASSERT_EQ(f.ResetWindowed(), D3D_OK);
    IDirect3DVertexBuffer9* gotVb = reinterpret_cast<IDirect3DVertexBuffer9*>(1);
    UINT offset = 9, stride = 9, freq = 9;
    ASSERT_EQ(device->GetStreamSource(0, &gotVb, &offset, &stride), D3D_OK);
    EXPECT_EQ(gotVb, nullptr);
    EXPECT_EQ(offset, 0u);
    EXPECT_EQ(stride, 0u);
    ASSERT_EQ(device->GetStreamSourceFreq(0, &freq), D3D_OK);
    EXPECT_EQ(freq, 1u);
    IDirect3DIndexBuffer9* gotIb = reinterpret_cast<IDirect3DIndexBuffer9*>(1);
    ASSERT_EQ(device->GetIndices(&gotIb), D3D_OK);
    EXPECT_EQ(gotIb, nullptr);
    EXPECT_EQ(RefCount(vb.get()), 1u);
    EXPECT_EQ(RefCount(ib.get()), 1u);
}

}  // namespace
