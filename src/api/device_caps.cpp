// soft9's D3DCAPS9: it claims exactly what soft9 implements, nothing more, so
// an application that reads its caps never takes a path that fails.
//
// After issue 2 a device can be created (every behavior flag), cleared,
// presented (windowed or full screen, intervals IMMEDIATE and ONE) and read
// back; it draws nothing yet. Every field below that is 0, or at the minimum
// D3D9 documents, is raised by the issue that implements it:
//   issue 3  textures (TextureCaps, MaxTextureWidth/Height, MaxVolumeExtent,
//            Caps2 dynamic textures / autogen mipmaps, StretchRectFilterCaps)
//   issue 4  vertex pipeline (VertexProcessingCaps, MaxActiveLights,
//            MaxUserClipPlanes, MaxVertexBlendMatrices, FVFCaps, MaxStreams,
//            MaxStreamStride, MaxPrimitiveCount, MaxVertexIndex, DeclTypes,
//            GuardBand*, MaxPointSize)
//   issue 5  rasterizer and pixel pipeline (PrimitiveMiscCaps, RasterCaps,
//            ZCmpCaps, blend/alpha/shade caps, filter and address caps,
//            StencilCaps, TextureOpCaps, MaxTextureBlendStages, multisampling,
//            DevCaps HWRASTERIZATION)
//   issue 6  shaders (VertexShaderVersion, PixelShaderVersion, VS20Caps,
//            PS20Caps, constants and instruction counts)
//   issue 8  gamma ramps, queries, the rest of the device
#include "api/device_caps.h"

#include <cstring>

namespace soft9 {

void FillDeviceCaps(D3DDEVTYPE deviceType, D3DCAPS9* caps) {
    std::memset(caps, 0, sizeof *caps);
    caps->DeviceType = deviceType;
    caps->AdapterOrdinal = 0;

    // Presentation: headless and windowed presents never wait for a vertical
    // blank, so IMMEDIATE and ONE (the two intervals every D3D9 device must
    // accept) are what Present does; TWO..FOUR would promise frame pacing.
    caps->PresentationIntervals = D3DPRESENT_INTERVAL_IMMEDIATE | D3DPRESENT_INTERVAL_ONE;

    // CreateDevice accepts D3DCREATE_HARDWARE_VERTEXPROCESSING and
    // D3DCREATE_PUREDEVICE (on Windows a device without these caps refuses
    // them). soft9's vertex processing is the same CPU pipeline for every
    // flag, so the flags are implemented; what that pipeline can do is
    // VertexProcessingCaps, still 0 until issue 4.
    caps->DevCaps = D3DDEVCAPS_HWTRANSFORMANDLIGHT | D3DDEVCAPS_PUREDEVICE;

    // Documented minimums: a D3D9 device has at least one stream and one
    // render target; a point size of 1 means "no point size control".
    caps->MaxStreams = 1;
    caps->NumSimultaneousRTs = 1;
    caps->MaxPointSize = 1.0f;

    // No shaders yet: version 0.0 of each type.
    caps->VertexShaderVersion = D3DVS_VERSION(0, 0);
    caps->PixelShaderVersion = D3DPS_VERSION(0, 0);

    // One adapter, its own group.
    caps->MasterAdapterOrdinal = 0;
    caps->AdapterOrdinalInGroup = 0;
    caps->NumberOfAdaptersInGroup = 1;
}

}  // namespace soft9
