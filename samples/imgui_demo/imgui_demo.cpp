// Sample "imgui_demo": Dear ImGui's demo window, drawn by its Direct3D 9
// renderer backend (imgui_impl_dx9.cpp from Debian's libimgui-dev, compiled
// unmodified against soft9's d3d9.h) on a soft9 HAL device.
// With --window it is interactive: an SDL2 window (the SDL_Window* is the
// HWND) with ImGui's SDL platform backend (imgui_impl_sdl.cpp, from the same
// package) for mouse and keyboard, resizable (the device is Reset to the new
// size through the backend's Invalidate/CreateDeviceObjects), until the
// window is closed. Headless (the default) it renders kHeadlessFrames frames
// with a fixed time step and no input and writes the last to the PNG.
// Usage: sample_imgui_demo [--window] [--frames N] [output.png]
#include <d3d9.h>

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_dx9.h>
#include <imgui_impl_sdl.h>

#include <cstdio>
#include <cstring>

#include "sample_window.h"

namespace {

constexpr unsigned kWidth = 1280;
constexpr unsigned kHeight = 800;
constexpr unsigned kHeadlessFrames = 3;
// The imgui examples' clear color (0.45, 0.55, 0.60).
const D3DCOLOR kClearColor = D3DCOLOR_XRGB(114, 140, 153);

D3DPRESENT_PARAMETERS PresentParameters(HWND window, unsigned width, unsigned height) {
    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = width;
    pp.BackBufferHeight = height;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    pp.hDeviceWindow = window;
    pp.PresentationInterval = D3DPRESENT_INTERVAL_IMMEDIATE;
    return pp;
}

// As imgui's example_win32_directx9: the backend's D3DPOOL_DEFAULT objects
// go before Reset and come back after it.
bool ResetDevice(IDirect3DDevice9* device, D3DPRESENT_PARAMETERS& pp) {
    ImGui_ImplDX9_InvalidateDeviceObjects();
    const HRESULT hr = device->Reset(&pp);
    if (FAILED(hr)) {
        std::fprintf(stderr, "Reset failed: 0x%08x\n", unsigned(hr));
        return false;
    }
    ImGui_ImplDX9_CreateDeviceObjects();
    return true;
}

// A small window of what renders the demo, and how fast.
void ShowRendererWindow() {
    ImGui::SetNextWindowPos(ImVec2(20, 20), ImGuiCond_FirstUseEver);
    ImGui::Begin("soft9");
    ImGui::Text("Dear ImGui %s, imgui_impl_dx9 on soft9", ImGui::GetVersion());
    ImGui::Text("%.2f ms/frame (%.0f FPS)", 1000.0 / double(ImGui::GetIO().Framerate),
                double(ImGui::GetIO().Framerate));
    ImGui::End();
}

// The window run's events: ImGui's SDL backend sees them all; false when
// the window was closed. `resized` is set when its size changed.
bool PumpEvents(SDL_Window* window, bool& resized) {
    bool open = true;
    SDL_Event event;
    while (SDL_PollEvent(&event)) {
        ImGui_ImplSDL2_ProcessEvent(&event);
        if (event.type == SDL_QUIT) open = false;
        if (event.type == SDL_WINDOWEVENT && event.window.windowID == SDL_GetWindowID(window)) {
            if (event.window.event == SDL_WINDOWEVENT_CLOSE) open = false;
            if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) resized = true;
        }
    }
    return open;
}

}  // namespace

int main(int argc, char** argv) {
    const sample::Options options = sample::ParseOptions(argc, argv, "imgui_demo.png");
    HWND window = sample::CreateSampleWindow(options, kWidth, kHeight, "soft9 sample: Dear ImGui (DX9 backend)");
    IDirect3D9* d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!window || !d3d) {
        std::fprintf(stderr, "no window or Direct3D\n");
        return 1;
    }
    SDL_Window* sdlWindow = options.window ? reinterpret_cast<SDL_Window*>(window) : nullptr;
    if (sdlWindow) SDL_SetWindowResizable(sdlWindow, SDL_TRUE);

    D3DPRESENT_PARAMETERS pp = PresentParameters(window, kWidth, kHeight);
    IDirect3DDevice9* device = nullptr;
    HRESULT hr = d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                   &pp, &device);
    if (FAILED(hr)) {
        std::fprintf(stderr, "CreateDevice failed: 0x%08x\n", unsigned(hr));
        return 1;
    }

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // every run starts with the default layout
    ImGui::StyleColorsDark();
    if (sdlWindow) {
        ImGui_ImplSDL2_InitForD3D(sdlWindow);
    } else {
        // Headless: no platform backend; a fixed display and time step.
        io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
        io.DeltaTime = 1.0f / 60.0f;
    }
    ImGui_ImplDX9_Init(device);

    bool saved = true;
    unsigned frame = 0;
    for (;; ++frame) {
        if (sdlWindow) {
            bool resized = false;
            if (!PumpEvents(sdlWindow, resized) || (options.frames != 0 && frame >= options.frames)) break;
            int width = 0, height = 0;
            SDL_GetWindowSize(sdlWindow, &width, &height);
            if (resized && width > 0 && height > 0) {
                pp.BackBufferWidth = UINT(width);
                pp.BackBufferHeight = UINT(height);
                if (!ResetDevice(device, pp)) break;
            }
            ImGui_ImplSDL2_NewFrame();
        } else if (frame >= kHeadlessFrames) {
            break;
        }
        ImGui_ImplDX9_NewFrame();
        ImGui::NewFrame();
        ShowRendererWindow();
        ImGui::ShowDemoWindow();
        ImGui::Render();

        device->SetRenderState(D3DRS_ZENABLE, FALSE);
        device->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
        device->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE);
        device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kClearColor, 1.0f, 0);
        if (SUCCEEDED(device->BeginScene())) {
            ImGui_ImplDX9_RenderDrawData(ImGui::GetDrawData());
            device->EndScene();
        }
        if (!sdlWindow && frame + 1 == kHeadlessFrames) saved = sample::SaveBackBuffer(device, options.output);
        hr = device->Present(nullptr, nullptr, nullptr, nullptr);
        if (hr == D3DERR_DEVICELOST && device->TestCooperativeLevel() == D3DERR_DEVICENOTRESET &&
            !ResetDevice(device, pp)) {
            break;
        }
    }

    ImGui_ImplDX9_Shutdown();
    if (sdlWindow) ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    device->Release();
    d3d->Release();
    sample::DestroySampleWindow(window);
    if (!sdlWindow) std::printf("frames %u\n", kHeadlessFrames);  // scripts/main.sh reports it
    return saved ? 0 : 1;
}
