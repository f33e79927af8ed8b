// The device: soft9's IDirect3DDevice9Ex (and so IDirect3DDevice9).
//
// The methods are spread over files by topic:
//   device_lifetime.cpp        creation, reference counting, Reset, simple queries
//   device_render_targets.cpp  render targets, depth stencil, viewport, scissor
//   device_clear.cpp           Clear
//   device_present.cpp         Present and the implicit swap chain's methods
//   device_surfaces.cpp        Create*Surface, GetRenderTargetData, GetFrontBufferData
//   device_state.cpp           render states, BeginScene/EndScene, small stored states
//   device_ex.cpp              the 9Ex methods
//   device_shaders.cpp         shader objects, bound shaders, shader constants
//   device_loss.cpp            Soft9SimulateDeviceLoss, TestCooperativeLevel, the lost state
//   device_swap_chains.cpp     CreateAdditionalSwapChain, GetSwapChain, SetDialogBoxMode
//   device_cursor.cpp          SetCursorProperties, SetCursorPosition, ShowCursor
//   device_validate.cpp        ValidateDevice
//   device_unimplemented.cpp   methods later issues implement
//
// Threading: with D3DCREATE_MULTITHREADED every method (and the methods of
// the device's resources) runs under one recursive mutex; without it D3D9
// promises nothing and soft9 takes no lock.
#pragma once

#include "api/base_texture.h"
#include "api/com_object.h"
#include "api/fixed_function_state.h"
#include "api/shader_state.h"
#include "api/state_block.h"
#include "api/texture_stage_state.h"
#include "api/vertex_input_state.h"
#include "core/geometry/screen_primitives.h"
#include "core/geometry/vertex_fetch.h"
#include "core/shader/shader_program.h"

#include <d3d9.h>

#include <array>
#include <functional>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace soft9 {

struct StageSampling;      // core/render/stage_sampling.h
struct ShaderVertexSetup;  // core/geometry/shader_vertex_stage.h


class Surface;
class SwapChain;
struct SurfaceSpec;
struct FrameBuffer;
struct PresentationContext;

// What CreateDevice fixed about a device (D3DDEVICE_CREATION_PARAMETERS and
// the answers the device asks its IDirect3D9 for).
struct DeviceCreation {
    IDirect3D9Ex* d3d = nullptr;
    UINT adapter = 0;
    D3DDEVTYPE deviceType = D3DDEVTYPE_HAL;
    HWND focusWindow = nullptr;
    DWORD behaviorFlags = 0;
    bool isEx = false;
    D3DCAPS9 caps{};
};

class Device final : public IDirect3DDevice9Ex {
public:
    static constexpr unsigned kMaxRenderTargets = 4;
    static constexpr unsigned kRenderStateCount = 256;
    // Texture bindings: 16 pixel samplers, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER0..3.
    static constexpr unsigned kTextureSlots = 21;
    // "There is a maximum of 65,536 (0x0000FFFF) palettes" (Texture Palettes).
    static constexpr UINT kPaletteCount = 65536;

    // Makes a device with the implicit swap chain (and automatic depth
    // stencil surface) for already validated and completed parameters.
    static HRESULT Create(const DeviceCreation& creation, const D3DPRESENT_PARAMETERS& params,
                          const D3DDISPLAYMODE& mode, Device** device);

    // ---- IUnknown (device_lifetime.cpp) ----
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** ppvObj) override;
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;
    // ---- IDirect3DDevice9 ----
    HRESULT STDMETHODCALLTYPE TestCooperativeLevel() override;
    UINT STDMETHODCALLTYPE GetAvailableTextureMem() override;
    HRESULT STDMETHODCALLTYPE EvictManagedResources() override;
    HRESULT STDMETHODCALLTYPE GetDirect3D(IDirect3D9** ppD3D9) override;
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(D3DCAPS9* pCaps) override;
    HRESULT STDMETHODCALLTYPE GetDisplayMode(UINT iSwapChain, D3DDISPLAYMODE* pMode) override;
    HRESULT STDMETHODCALLTYPE GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS* pParameters) override;
    HRESULT STDMETHODCALLTYPE SetCursorProperties(UINT XHotSpot, UINT YHotSpot,
                                                  IDirect3DSurface9* pCursorBitmap) override;
    void STDMETHODCALLTYPE SetCursorPosition(int X, int Y, DWORD Flags) override;
    BOOL STDMETHODCALLTYPE ShowCursor(BOOL bShow) override;
    HRESULT STDMETHODCALLTYPE CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS* pPresentationParameters,
                                                        IDirect3DSwapChain9** pSwapChain) override;
    HRESULT STDMETHODCALLTYPE GetSwapChain(UINT iSwapChain, IDirect3DSwapChain9** pSwapChain) override;
    UINT STDMETHODCALLTYPE GetNumberOfSwapChains() override;
    HRESULT STDMETHODCALLTYPE Reset(D3DPRESENT_PARAMETERS* pPresentationParameters) override;
    HRESULT STDMETHODCALLTYPE Present(const RECT* pSourceRect, const RECT* pDestRect, HWND hDestWindowOverride,
                                      const RGNDATA* pDirtyRegion) override;
    HRESULT STDMETHODCALLTYPE GetBackBuffer(UINT iSwapChain, UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
                                            IDirect3DSurface9** ppBackBuffer) override;
    HRESULT STDMETHODCALLTYPE GetRasterStatus(UINT iSwapChain, D3DRASTER_STATUS* pRasterStatus) override;
    HRESULT STDMETHODCALLTYPE SetDialogBoxMode(BOOL bEnableDialogs) override;
    void STDMETHODCALLTYPE SetGammaRamp(UINT iSwapChain, DWORD Flags, const D3DGAMMARAMP* pRamp) override;
    void STDMETHODCALLTYPE GetGammaRamp(UINT iSwapChain, D3DGAMMARAMP* pRamp) override;
    HRESULT STDMETHODCALLTYPE CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                            D3DPOOL Pool, IDirect3DTexture9** ppTexture,
                                            HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage,
                                                  D3DFORMAT Format, D3DPOOL Pool,
                                                  IDirect3DVolumeTexture9** ppVolumeTexture,
                                                  HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                                D3DPOOL Pool, IDirect3DCubeTexture9** ppCubeTexture,
                                                HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
                                                 IDirect3DVertexBuffer9** ppVertexBuffer,
                                                 HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                IDirect3DIndexBuffer9** ppIndexBuffer, HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format,
                                                 D3DMULTISAMPLE_TYPE MultiSample, DWORD MultisampleQuality,
                                                 BOOL Lockable, IDirect3DSurface9** ppSurface,
                                                 HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format,
                                                        D3DMULTISAMPLE_TYPE MultiSample, DWORD MultisampleQuality,
                                                        BOOL Discard, IDirect3DSurface9** ppSurface,
                                                        HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE UpdateSurface(IDirect3DSurface9* pSourceSurface, const RECT* pSourceRect,
                                            IDirect3DSurface9* pDestinationSurface, const POINT* pDestPoint) override;
    HRESULT STDMETHODCALLTYPE UpdateTexture(IDirect3DBaseTexture9* pSourceTexture,
                                            IDirect3DBaseTexture9* pDestinationTexture) override;
    HRESULT STDMETHODCALLTYPE GetRenderTargetData(IDirect3DSurface9* pRenderTarget,
                                                  IDirect3DSurface9* pDestSurface) override;
    HRESULT STDMETHODCALLTYPE GetFrontBufferData(UINT iSwapChain, IDirect3DSurface9* pDestSurface) override;
    HRESULT STDMETHODCALLTYPE StretchRect(IDirect3DSurface9* pSourceSurface, const RECT* pSourceRect,
                                          IDirect3DSurface9* pDestSurface, const RECT* pDestRect,
                                          D3DTEXTUREFILTERTYPE Filter) override;
    HRESULT STDMETHODCALLTYPE ColorFill(IDirect3DSurface9* pSurface, const RECT* pRect, D3DCOLOR color) override;
    HRESULT STDMETHODCALLTYPE CreateOffscreenPlainSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DPOOL Pool,
                                                          IDirect3DSurface9** ppSurface,
                                                          HANDLE* pSharedHandle) override;
    HRESULT STDMETHODCALLTYPE SetRenderTarget(DWORD RenderTargetIndex, IDirect3DSurface9* pRenderTarget) override;
    HRESULT STDMETHODCALLTYPE GetRenderTarget(DWORD RenderTargetIndex, IDirect3DSurface9** ppRenderTarget) override;
    HRESULT STDMETHODCALLTYPE SetDepthStencilSurface(IDirect3DSurface9* pNewZStencil) override;
    HRESULT STDMETHODCALLTYPE GetDepthStencilSurface(IDirect3DSurface9** ppZStencilSurface) override;
    HRESULT STDMETHODCALLTYPE BeginScene() override;
    HRESULT STDMETHODCALLTYPE EndScene() override;
    HRESULT STDMETHODCALLTYPE Clear(DWORD Count, const D3DRECT* pRects, DWORD Flags, D3DCOLOR Color, float Z,
                                    DWORD Stencil) override;
    HRESULT STDMETHODCALLTYPE SetTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX* pMatrix) override;
    HRESULT STDMETHODCALLTYPE GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX* pMatrix) override;
    HRESULT STDMETHODCALLTYPE MultiplyTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX* pMatrix) override;
    HRESULT STDMETHODCALLTYPE SetViewport(const D3DVIEWPORT9* pViewport) override;
    HRESULT STDMETHODCALLTYPE GetViewport(D3DVIEWPORT9* pViewport) override;
    HRESULT STDMETHODCALLTYPE SetMaterial(const D3DMATERIAL9* pMaterial) override;
    HRESULT STDMETHODCALLTYPE GetMaterial(D3DMATERIAL9* pMaterial) override;
    HRESULT STDMETHODCALLTYPE SetLight(DWORD Index, const D3DLIGHT9* pLight) override;
    HRESULT STDMETHODCALLTYPE GetLight(DWORD Index, D3DLIGHT9* pLight) override;
    HRESULT STDMETHODCALLTYPE LightEnable(DWORD Index, BOOL Enable) override;
    HRESULT STDMETHODCALLTYPE GetLightEnable(DWORD Index, BOOL* pEnable) override;
    HRESULT STDMETHODCALLTYPE SetClipPlane(DWORD Index, const float* pPlane) override;
    HRESULT STDMETHODCALLTYPE GetClipPlane(DWORD Index, float* pPlane) override;
    HRESULT STDMETHODCALLTYPE SetRenderState(D3DRENDERSTATETYPE State, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE GetRenderState(D3DRENDERSTATETYPE State, DWORD* pValue) override;
    HRESULT STDMETHODCALLTYPE CreateStateBlock(D3DSTATEBLOCKTYPE Type, IDirect3DStateBlock9** ppSB) override;
    HRESULT STDMETHODCALLTYPE BeginStateBlock() override;
    HRESULT STDMETHODCALLTYPE EndStateBlock(IDirect3DStateBlock9** ppSB) override;
    HRESULT STDMETHODCALLTYPE SetClipStatus(const D3DCLIPSTATUS9* pClipStatus) override;
    HRESULT STDMETHODCALLTYPE GetClipStatus(D3DCLIPSTATUS9* pClipStatus) override;
    HRESULT STDMETHODCALLTYPE GetTexture(DWORD Stage, IDirect3DBaseTexture9** ppTexture) override;
    HRESULT STDMETHODCALLTYPE SetTexture(DWORD Stage, IDirect3DBaseTexture9* pTexture) override;
    HRESULT STDMETHODCALLTYPE GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD* pValue) override;
    HRESULT STDMETHODCALLTYPE SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE GetSamplerState(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD* pValue) override;
    HRESULT STDMETHODCALLTYPE SetSamplerState(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE ValidateDevice(DWORD* pNumPasses) override;
    HRESULT STDMETHODCALLTYPE SetPaletteEntries(UINT PaletteNumber, const PALETTEENTRY* pEntries) override;
    HRESULT STDMETHODCALLTYPE GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY* pEntries) override;
    HRESULT STDMETHODCALLTYPE SetCurrentTexturePalette(UINT PaletteNumber) override;
    HRESULT STDMETHODCALLTYPE GetCurrentTexturePalette(UINT* PaletteNumber) override;
    HRESULT STDMETHODCALLTYPE SetScissorRect(const RECT* pRect) override;
    HRESULT STDMETHODCALLTYPE GetScissorRect(RECT* pRect) override;
    HRESULT STDMETHODCALLTYPE SetSoftwareVertexProcessing(BOOL bSoftware) override;
    BOOL STDMETHODCALLTYPE GetSoftwareVertexProcessing() override;
    HRESULT STDMETHODCALLTYPE SetNPatchMode(float nSegments) override;
    float STDMETHODCALLTYPE GetNPatchMode() override;
    HRESULT STDMETHODCALLTYPE DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex,
                                            UINT PrimitiveCount) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, INT BaseVertexIndex,
                                                   UINT MinVertexIndex, UINT NumVertices, UINT startIndex,
                                                   UINT primCount) override;
    HRESULT STDMETHODCALLTYPE DrawPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
                                              const void* pVertexStreamZeroData, UINT VertexStreamZeroStride) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex,
                                                     UINT NumVertices, UINT PrimitiveCount, const void* pIndexData,
                                                     D3DFORMAT IndexDataFormat, const void* pVertexStreamZeroData,
                                                     UINT VertexStreamZeroStride) override;
    HRESULT STDMETHODCALLTYPE ProcessVertices(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount,
                                              IDirect3DVertexBuffer9* pDestBuffer,
                                              IDirect3DVertexDeclaration9* pVertexDecl, DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE CreateVertexDeclaration(const D3DVERTEXELEMENT9* pVertexElements,
                                                      IDirect3DVertexDeclaration9** ppDecl) override;
    HRESULT STDMETHODCALLTYPE SetVertexDeclaration(IDirect3DVertexDeclaration9* pDecl) override;
    HRESULT STDMETHODCALLTYPE GetVertexDeclaration(IDirect3DVertexDeclaration9** ppDecl) override;
    HRESULT STDMETHODCALLTYPE SetFVF(DWORD FVF) override;
    HRESULT STDMETHODCALLTYPE GetFVF(DWORD* pFVF) override;
    HRESULT STDMETHODCALLTYPE CreateVertexShader(const DWORD* pFunction, IDirect3DVertexShader9** ppShader) override;
    HRESULT STDMETHODCALLTYPE SetVertexShader(IDirect3DVertexShader9* pShader) override;
    HRESULT STDMETHODCALLTYPE GetVertexShader(IDirect3DVertexShader9** ppShader) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantF(UINT StartRegister, const float* pConstantData,
                                                       UINT Vector4fCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantF(UINT StartRegister, float* pConstantData,
                                                       UINT Vector4fCount) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantI(UINT StartRegister, const int* pConstantData,
                                                       UINT Vector4iCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantI(UINT StartRegister, int* pConstantData,
                                                       UINT Vector4iCount) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantB(UINT StartRegister, const BOOL* pConstantData,
                                                       UINT BoolCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantB(UINT StartRegister, BOOL* pConstantData,
                                                       UINT BoolCount) override;
    HRESULT STDMETHODCALLTYPE SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer9* pStreamData,
                                              UINT OffsetInBytes, UINT Stride) override;
    HRESULT STDMETHODCALLTYPE GetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer9** ppStreamData,
                                              UINT* pOffsetInBytes, UINT* pStride) override;
    HRESULT STDMETHODCALLTYPE SetStreamSourceFreq(UINT StreamNumber, UINT Setting) override;
    HRESULT STDMETHODCALLTYPE GetStreamSourceFreq(UINT StreamNumber, UINT* pSetting) override;
    HRESULT STDMETHODCALLTYPE SetIndices(IDirect3DIndexBuffer9* pIndexData) override;
    HRESULT STDMETHODCALLTYPE GetIndices(IDirect3DIndexBuffer9** ppIndexData) override;
    HRESULT STDMETHODCALLTYPE CreatePixelShader(const DWORD* pFunction, IDirect3DPixelShader9** ppShader) override;
    HRESULT STDMETHODCALLTYPE SetPixelShader(IDirect3DPixelShader9* pShader) override;
    HRESULT STDMETHODCALLTYPE GetPixelShader(IDirect3DPixelShader9** ppShader) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantF(UINT StartRegister, const float* pConstantData,
                                                      UINT Vector4fCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantF(UINT StartRegister, float* pConstantData,
                                                      UINT Vector4fCount) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantI(UINT StartRegister, const int* pConstantData,
                                                      UINT Vector4iCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantI(UINT StartRegister, int* pConstantData,
                                                      UINT Vector4iCount) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantB(UINT StartRegister, const BOOL* pConstantData,
                                                      UINT BoolCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantB(UINT StartRegister, BOOL* pConstantData, UINT BoolCount) override;
    HRESULT STDMETHODCALLTYPE DrawRectPatch(UINT Handle, const float* pNumSegs,
                                            const D3DRECTPATCH_INFO* pRectPatchInfo) override;
    HRESULT STDMETHODCALLTYPE DrawTriPatch(UINT Handle, const float* pNumSegs,
                                           const D3DTRIPATCH_INFO* pTriPatchInfo) override;
    HRESULT STDMETHODCALLTYPE DeletePatch(UINT Handle) override;
    HRESULT STDMETHODCALLTYPE CreateQuery(D3DQUERYTYPE Type, IDirect3DQuery9** ppQuery) override;
    // ---- IDirect3DDevice9Ex (device_ex.cpp) ----
    HRESULT STDMETHODCALLTYPE SetConvolutionMonoKernel(UINT width, UINT height, float* rows, float* columns) override;
    HRESULT STDMETHODCALLTYPE ComposeRects(IDirect3DSurface9* pSrc, IDirect3DSurface9* pDst,
                                           IDirect3DVertexBuffer9* pSrcRectDescs, UINT NumRects,
                                           IDirect3DVertexBuffer9* pDstRectDescs, D3DCOMPOSERECTSOP Operation,
                                           int Xoffset, int Yoffset) override;
    HRESULT STDMETHODCALLTYPE PresentEx(const RECT* pSourceRect, const RECT* pDestRect, HWND hDestWindowOverride,
                                        const RGNDATA* pDirtyRegion, DWORD dwFlags) override;
    HRESULT STDMETHODCALLTYPE GetGPUThreadPriority(INT* pPriority) override;
    HRESULT STDMETHODCALLTYPE SetGPUThreadPriority(INT Priority) override;
    HRESULT STDMETHODCALLTYPE WaitForVBlank(UINT iSwapChain) override;
    HRESULT STDMETHODCALLTYPE CheckResourceResidency(IDirect3DResource9** pResourceArray, UINT32 NumResources) override;
    HRESULT STDMETHODCALLTYPE SetMaximumFrameLatency(UINT MaxLatency) override;
    HRESULT STDMETHODCALLTYPE GetMaximumFrameLatency(UINT* pMaxLatency) override;
    HRESULT STDMETHODCALLTYPE CheckDeviceState(HWND hDestinationWindow) override;
    HRESULT STDMETHODCALLTYPE CreateRenderTargetEx(UINT Width, UINT Height, D3DFORMAT Format,
                                                   D3DMULTISAMPLE_TYPE MultiSample, DWORD MultisampleQuality,
                                                   BOOL Lockable, IDirect3DSurface9** ppSurface, HANDLE* pSharedHandle,
                                                   DWORD Usage) override;
    HRESULT STDMETHODCALLTYPE CreateOffscreenPlainSurfaceEx(UINT Width, UINT Height, D3DFORMAT Format, D3DPOOL Pool,
                                                            IDirect3DSurface9** ppSurface, HANDLE* pSharedHandle,
                                                            DWORD Usage) override;
    HRESULT STDMETHODCALLTYPE CreateDepthStencilSurfaceEx(UINT Width, UINT Height, D3DFORMAT Format,
                                                          D3DMULTISAMPLE_TYPE MultiSample, DWORD MultisampleQuality,
                                                          BOOL Discard, IDirect3DSurface9** ppSurface,
                                                          HANDLE* pSharedHandle, DWORD Usage) override;
    HRESULT STDMETHODCALLTYPE ResetEx(D3DPRESENT_PARAMETERS* pPresentationParameters,
                                      D3DDISPLAYMODEEX* pFullscreenDisplayMode) override;
    HRESULT STDMETHODCALLTYPE GetDisplayModeEx(UINT iSwapChain, D3DDISPLAYMODEEX* pMode,
                                               D3DDISPLAYROTATION* pRotation) override;

    // ---- soft9 internals ----
    // Locks the device mutex when the device is MULTITHREADED.
    std::unique_lock<std::recursive_mutex> Guard() {
        return multithreaded_ ? std::unique_lock<std::recursive_mutex>(mutex_)
                              : std::unique_lock<std::recursive_mutex>();
    }
    bool IsEx() const { return creation_.isEx; }
    const D3DCAPS9& Caps() const { return creation_.caps; }
    IDirect3D9Ex* Direct3D() const { return creation_.d3d; }
    bool InScene() const { return inScene_; }
    Surface* CurrentRenderTarget(unsigned index) const { return renderTargets_[index].Get(); }
    // The display format resources are checked against (CheckDeviceFormat's
    // AdapterFormat): the format of the display mode the device runs in.
    D3DFORMAT AdapterFormat() const { return adapterFormat_; }
    // D3DPOOL_DEFAULT resources the application made and still has
    // (non-Ex Reset refuses to run while there are any).
    void AddDefaultPoolResource() { ++defaultPoolResources_; }
    void RemoveDefaultPoolResource() { --defaultPoolResources_; }
    // Occlusion queries (api/query.h): while one is building, draws add the
    // samples that pass their tests to a running count.
    void BeginOcclusionCount() { ++occlusionQueriesBuilding_; }
    void EndOcclusionCount() { --occlusionQueriesBuilding_; }
    uint64_t OcclusionSamples() const { return occlusionSamples_.load(); }

    // Internal (tests): called with every draw's screen-space primitives,
    // the geometry stage's output that the rasterizer (issue 5) consumes.
    using DrawObserver = std::function<void(const ScreenPrimitives&)>;
    void SetDrawObserver(DrawObserver observer) { drawObserver_ = std::move(observer); }

private:
    // Reads the device's state (Capture) and calls its Set* methods (Apply).
    friend class StateBlock;

    explicit Device(const DeviceCreation& creation);
    ~Device();

    // Builds the implicit swap chain and automatic depth stencil surface for
    // `params` and makes them current (CreateDevice and Reset).
    HRESULT BuildPresentation(const D3DPRESENT_PARAMETERS& params, const D3DDISPLAYMODE& mode);
    // Render states, viewport, scissor and bindings as after CreateDevice.
    void ResetStateToDefaults();
    HRESULT ResetWithMode(D3DPRESENT_PARAMETERS* params, const D3DDISPLAYMODEEX* fullscreenMode);
    // The implicit swap chain for index `swapChain`, or nullptr.
    SwapChain* SwapChainAt(UINT swapChain) const;
    // Viewport and scissor rect covering all of `target`.
    void ResetViewportAndScissor(const Surface& target);
    bool IsValidRenderState(D3DRENDERSTATETYPE state) const;
    HRESULT CreateStandaloneSurface(const SurfaceSpec& spec, IDirect3DSurface9** surface);
    HRESULT CreateRenderTargetImpl(UINT width, UINT height, D3DFORMAT format, D3DMULTISAMPLE_TYPE multiSample,
                                   DWORD quality, BOOL lockable, IDirect3DSurface9** surface, HANDLE* sharedHandle,
                                   DWORD usage);
    HRESULT CreateDepthStencilImpl(UINT width, UINT height, D3DFORMAT format, D3DMULTISAMPLE_TYPE multiSample,
                                   DWORD quality, BOOL discard, IDirect3DSurface9** surface, HANDLE* sharedHandle,
                                   DWORD usage);
    HRESULT CreateOffscreenImpl(UINT width, UINT height, D3DFORMAT format, D3DPOOL pool,
                                IDirect3DSurface9** surface, HANDLE* sharedHandle, DWORD usage);
    HRESULT ValidateMultiSample(D3DFORMAT format, D3DMULTISAMPLE_TYPE type, DWORD quality) const;
    // device_textures.cpp: the CreateTexture/CreateCubeTexture/
    // CreateVolumeTexture rules; fills spec->levels and spec->autoGen.
    HRESULT ValidateTextureSpec(TextureSpec* spec, UINT requestedLevels) const;
    // Drops every texture binding (Reset, destruction).
    void UnbindTextures();

    // device_draws.cpp: one draw, after validation.
    struct DrawRequest {
        D3DPRIMITIVETYPE type = D3DPT_TRIANGLELIST;
        UINT primitiveCount = 0;
        VertexStreamView streams[16];
        std::vector<int64_t> sequence;  // vertex index of each draw vertex
        UINT instances = 0;             // 0: not instanced
    };
    // The storage a draw reads from bound buffers, copied so the bytes stay
    // valid whatever a DISCARD lock does later.
    struct DrawBuffers {
        std::shared_ptr<BufferStorage> vertexStorage[16];
        std::shared_ptr<BufferStorage> indexStorage;
    };
    DrawRequest BoundStreamsRequest(D3DPRIMITIVETYPE type, UINT primitiveCount, DrawBuffers* buffers) const;
    bool IsDrawable(D3DPRIMITIVETYPE type, UINT primitiveCount) const;
    bool AnyReadBufferLocked(bool indexed) const;
    void RunDraw(const DrawRequest& request);
    void BindStreamView(unsigned stream, std::shared_ptr<BufferStorage>* keep, VertexStreamView* view) const;
    void UnbindStreamZero();
    // The pixel pipeline's setup for a draw now (nullptr: nothing to draw),
    // built into pixelSetup_ (valid until the next build).
    struct PixelPipelineSetup* BuildPixelSetup();
    const PALETTEENTRY* CurrentPaletteEntries() const;
    void ProcessBoundVertices(const InputLayout& layout, const ShaderVertexSetup* shader,
                              const struct FfVertexSetup& setup, UINT start, UINT count,
                              struct DrawVertices* out) const;
    HRESULT ProcessVerticesWithShader(const ShaderProgram& program, UINT srcStartIndex, UINT destIndex,
                                      UINT vertexCount, class VertexBuffer& destination,
                                      const struct DestinationFormat& format);
    // The shader constant files as the engine reads them; the pixel one
    // also carries the texture stages' bump-environment states.
    ShaderConstants VertexShaderConstants() const;
    ShaderConstants PixelShaderConstants();
    std::unique_ptr<StageSampling[]> BuildVertexSampling(const ShaderProgram& program, ShaderVertexSetup* setup);
    // After a draw: AUTOGENMIPMAP textures rendered into need new sub-levels.
    void MarkRenderTargetTexturesStale();

    DeviceCreation creation_;
    ComRef<IDirect3D9Ex> d3dRef_;
    std::atomic<ULONG> refs_{1};
    const bool multithreaded_;
    std::recursive_mutex mutex_;

    D3DFORMAT adapterFormat_ = D3DFMT_X8R8G8B8;
    HoldPtr<SwapChain> swapChain_;
    HoldPtr<Surface> autoDepthStencil_;
    HoldPtr<Surface> renderTargets_[kMaxRenderTargets];
    HoldPtr<Surface> depthStencil_;
    std::atomic<int> defaultPoolResources_{0};
    HoldPtr<TextureBase> textures_[kTextureSlots];
    std::map<UINT, std::array<PALETTEENTRY, 256>> palettes_;  // sparse: only the palettes set
    UINT currentPalette_ = 0;

    D3DVIEWPORT9 viewport_{};
    RECT scissorRect_{};
    DWORD renderStates_[kRenderStateCount] = {};
    VertexInputState vertexInput_;     // issue 4: vertex_input_state.h
    FixedFunctionState fixedFunction_; // issue 4: fixed_function_state.h
    TextureStageState textureStages_;  // texture_stage_state.h
    ShaderState shaders_;              // issue 6: shader_state.h
    float bumpEnvironment_[8][6] = {};  // per draw: ShaderConstants::bumpEnvironment
    unsigned occlusionQueriesBuilding_ = 0;
    std::atomic<uint64_t> occlusionSamples_{0};
    std::shared_ptr<struct PixelPipelineSetup> pixelSetup_;  // reused by every draw (pixel_state.h)
    bool inScene_ = false;
    DrawObserver drawObserver_;
    BOOL softwareVertexProcessing_ = FALSE;
    float nPatchSegments_ = 0.0f;
    // The block BeginStateBlock opened (device_state_blocks.cpp): while set,
    // Set* methods record into it instead of changing the device.
    HoldPtr<StateBlock> recording_;
    INT gpuThreadPriority_ = 0;
    UINT maximumFrameLatency_ = 3;

    // ---- issue 8: lost devices (device_loss.cpp), additional swap chains
    // (device_swap_chains.cpp), the cursor (device_cursor.cpp) ----
public:
    // The implementation behind an IDirect3DDevice9 soft9 made, or nullptr
    // for NULL and foreign objects. No reference is added.
    static Device* FromInterface(IDirect3DDevice9* device);
    // The private identifier QueryInterface answers with the Device itself.
    static constexpr GUID kDeviceImplementationIid = {
        0x50f7a1c3, 0x5e2b, 0x4c61, {0x9a, 0x0d, 0x73, 0x6f, 0x66, 0x74, 0x39, 0x44}};
    // Soft9SimulateDeviceLoss: the device becomes lost (9Ex: hung).
    void SimulateLoss();
    // Whether rendering is discarded: the device is lost (or, 9Ex, hung).
    bool IsLost() const { return lossState_.load() != LossState::kOperational; }
    // What the methods that report device loss answer while IsLost():
    // D3DERR_DEVICELOST, or D3DERR_DEVICEHUNG on a 9Ex device; D3D_OK otherwise.
    HRESULT LossStatus() const;
    // After a present of `chain` wrote `frame` (its mutex held): draws the
    // cursor when `chain` is the implicit swap chain and the cursor is shown.
    void DrawCursorInto(const SwapChain& chain, FrameBuffer& frame) const;
    // Drops the additional swap chains nothing holds any more (their last
    // public reference went, no back buffer is held or bound).
    void ForgetReleasedSwapChains();

private:
    enum class LossState { kOperational, kLost, kNotReset, kHung };
    // Reset's own work after the lost-state rules (device_lifetime.cpp).
    HRESULT ResetPresentation(D3DPRESENT_PARAMETERS* params, const D3DDISPLAYMODEEX* fullscreenMode);
    bool IsBoundRenderTargetOf(const SwapChain& chain) const;
    // The adapter and rules CompletePresentParameters checks against.
    PresentationContext PresentationRules() const;
    // SetDialogBoxMode's conditions on a swap chain's parameters.
    bool DialogBoxModeAllows(const D3DPRESENT_PARAMETERS& params) const;
    std::atomic<LossState> lossState_{LossState::kOperational};
    // Made by CreateAdditionalSwapChain; GetSwapChain(1 + i) is element i.
    std::vector<HoldPtr<SwapChain>> additionalSwapChains_;
    struct Cursor {
        std::vector<uint32_t> image;  // A8R8G8B8, width * height; empty: none set
        UINT width = 0, height = 0;
        UINT hotSpotX = 0, hotSpotY = 0;
        int x = 0, y = 0;
        BOOL visible = FALSE;
    } cursor_;
    BOOL dialogBoxMode_ = FALSE;

    // ---- issue 8 (states, 9Ex, threads) ----
    // D3DCREATE_PUREDEVICE: the Get methods whose reference says they "will
    // not return device state" (GetRenderState, GetTextureStageState,
    // GetSamplerState, GetTransform, GetMaterial, GetLight, GetLightEnable,
    // GetClipPlane) refuse.
    bool IsPure() const { return (creation_.behaviorFlags & D3DCREATE_PUREDEVICE) != 0; }
    // SetConvolutionMonoKernel's kernel (device_compose_rects.cpp): stored
    // for the 9Ex text-filtering path, which soft9 does not use for
    // ComposeRects (that method only combines 1-bit masks).
    UINT monoKernelWidth_ = 0;
    UINT monoKernelHeight_ = 0;
    std::vector<float> monoKernelRows_;
    std::vector<float> monoKernelColumns_;
};

}  // namespace soft9
