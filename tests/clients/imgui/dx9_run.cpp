// The demo through imgui_impl_dx9.cpp (Debian's file, compiled unmodified
// against soft9's d3d9.h) on a soft9 HAL device, with the frame loop and the
// lost-device handling of imgui's example_win32_directx9.
#include <d3d9.h>
#include <soft9/soft9.h>

#include <imgui.h>
#include <imgui_impl_dx9.h>

#include <cstdio>
#include <cstring>

#include "demo_run.h"
#include "demo_script.h"
#include "dx9_state_snapshot.h"

namespace imgui_client {
namespace {

std::string HrText(const char* what, HRESULT hr) {
    char text[96];
    std::snprintf(text, sizeof(text), "%s: 0x%08x", what, unsigned(hr));
    return text;
}

D3DPRESENT_PARAMETERS PresentParameters(HWND window) {
    // As the example: a windowed, discarded back buffer with a D16 depth buffer.
    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = kDisplayWidth;
    pp.BackBufferHeight = kDisplayHeight;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    pp.hDeviceWindow = window;
    pp.PresentationInterval = D3DPRESENT_INTERVAL_IMMEDIATE;
    return pp;
}

// The back buffer's pixels, through GetRenderTargetData into a system-memory
// surface (the back buffer is not lockable).
HRESULT ReadBackBuffer(IDirect3DDevice9* device, IDirect3DSurface9* sysmem, Image& image) {
    IDirect3DSurface9* backBuffer = nullptr;
    HRESULT hr = device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer);
    if (FAILED(hr)) return hr;
    hr = device->GetRenderTargetData(backBuffer, sysmem);
    backBuffer->Release();
    if (FAILED(hr)) return hr;
    D3DLOCKED_RECT locked;
    hr = sysmem->LockRect(&locked, nullptr, D3DLOCK_READONLY);
    if (FAILED(hr)) return hr;
    image.width = kDisplayWidth;
    image.height = kDisplayHeight;
    image.rgb.resize(size_t(kDisplayWidth) * kDisplayHeight * 3);
    for (int y = 0; y < kDisplayHeight; ++y) {
        const uint8_t* row = static_cast<const uint8_t*>(locked.pBits) + size_t(y) * locked.Pitch;
        for (int x = 0; x < kDisplayWidth; ++x) {
            uint8_t* out = &image.rgb[(size_t(y) * kDisplayWidth + x) * 3];
            out[0] = row[x * 4 + 2];  // X8R8G8B8 is B, G, R, X in memory
            out[1] = row[x * 4 + 1];
            out[2] = row[x * 4 + 0];
        }
    }
    return sysmem->UnlockRect();
}

// example_win32_directx9's ResetDevice.
HRESULT ResetDevice(IDirect3DDevice9* device, D3DPRESENT_PARAMETERS& pp) {
    ImGui_ImplDX9_InvalidateDeviceObjects();
    const HRESULT hr = device->Reset(&pp);
    if (FAILED(hr)) return hr;
    ImGui_ImplDX9_CreateDeviceObjects();
    return D3D_OK;
}

struct Soft9Device {
    HWND window = nullptr;
    IDirect3D9* d3d = nullptr;
    IDirect3DDevice9* device = nullptr;
    IDirect3DSurface9* readback = nullptr;
    ~Soft9Device() {
        if (readback) readback->Release();
        if (device) device->Release();
        if (d3d) d3d->Release();
        if (window) Soft9DestroyHeadlessWindow(window);
    }
};

}  // namespace

RunResult RunDx9OnSoft9(const RunOptions& options) {
    RunResult result;
    result.renderer = "soft9 " + std::string(Soft9GetVersionString()) + ", " +
                      std::to_string(Soft9GetWorkerThreadCount()) + " threads";
    Soft9Device s;
    s.window = Soft9CreateHeadlessWindow(kDisplayWidth, kDisplayHeight);
    s.d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!s.window || !s.d3d) return result.error = "no headless window or Direct3D9", result;
    D3DPRESENT_PARAMETERS pp = PresentParameters(s.window);
    HRESULT hr = s.d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, s.window,
                                     D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &s.device);
    if (FAILED(hr)) return result.error = HrText("CreateDevice", hr), result;
    hr = s.device->CreateOffscreenPlainSurface(kDisplayWidth, kDisplayHeight, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM,
                                               &s.readback, nullptr);
    if (FAILED(hr)) return result.error = HrText("CreateOffscreenPlainSurface", hr), result;

    CreateDemoContext();
    ImGui_ImplDX9_Init(s.device);
    double renderMs = 0, imguiMs = 0;
    size_t nextCapture = 0;
    for (int frame = 0; frame < kFrameCount && result.error.empty(); ++frame) {
        const double start = NowMs();
        ImGui_ImplDX9_NewFrame();
        ImDrawData* drawData = BuildDemoFrame(frame);
        const double built = NowMs();

        s.device->SetRenderState(D3DRS_ZENABLE, FALSE);
        s.device->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
        s.device->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE);
        s.device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER,
                        D3DCOLOR_RGBA(kClearRed, kClearGreen, kClearBlue, 255), 1.0f, 0);
        // A scissor rectangle of the application's own, which the backend's
        // state block must give back with everything else it changes.
        const RECT applicationScissor = {8, 8, kDisplayWidth / 2, kDisplayHeight / 2};
        s.device->SetScissorRect(&applicationScissor);
        if (SUCCEEDED(s.device->BeginScene())) {
            const DeviceStateSnapshot before = TakeDeviceStateSnapshot(s.device);
            ImGui_ImplDX9_RenderDrawData(drawData);
            const std::string changed = FirstDifference(before, TakeDeviceStateSnapshot(s.device));
            if (!changed.empty())
                result.error = "frame " + std::to_string(frame) + ": RenderDrawData did not restore " + changed;
            s.device->EndScene();
        }
        double beforeCapture = NowMs(), afterCapture = beforeCapture;
        if (nextCapture < options.captureFrames.size() && options.captureFrames[nextCapture] == frame) {
            Image image;
            hr = ReadBackBuffer(s.device, s.readback, image);
            if (FAILED(hr)) result.error = HrText("reading the back buffer", hr);
            result.captures.push_back(std::move(image));
            ++nextCapture;
            afterCapture = NowMs();
        }
        hr = s.device->Present(nullptr, nullptr, nullptr, nullptr);
        // example_win32_directx9: a lost device is reset once it can be.
        if (hr == D3DERR_DEVICELOST) {
            const HRESULT cooperative = s.device->TestCooperativeLevel();
            result.notes.push_back("frame " + std::to_string(frame) + ": Present: D3DERR_DEVICELOST, " +
                                   HrText("TestCooperativeLevel", cooperative));
            if (cooperative == D3DERR_DEVICENOTRESET) {
                hr = ResetDevice(s.device, pp);
                if (FAILED(hr)) result.error = HrText("Reset", hr);
                result.notes.push_back("frame " + std::to_string(frame) + ": device reset");
                result.resetFrame = frame;
            }
        } else if (FAILED(hr)) {
            result.error = HrText("Present", hr);
        }
        if (frame == options.loseDeviceAfterFrame) {
            hr = Soft9SimulateDeviceLoss(s.device);
            if (FAILED(hr)) result.error = HrText("Soft9SimulateDeviceLoss", hr);
            result.notes.push_back("frame " + std::to_string(frame) + ": device lost (Soft9SimulateDeviceLoss)");
        }
        const double end = NowMs();
        // The first frame also builds the font texture: the averages leave it out.
        if (frame > 0) {
            imguiMs += built - start;
            renderMs += (end - built) - (afterCapture - beforeCapture);
        }
    }
    result.renderMsPerFrame = renderMs / (kFrameCount - 1);
    result.imguiMsPerFrame = imguiMs / (kFrameCount - 1);
    result.scriptCheck = CheckScriptEffects();
    ImGui_ImplDX9_Shutdown();
    DestroyDemoContext();
    return result;
}

}  // namespace imgui_client
