// The reference: the same script through imgui_impl_opengl2.cpp (from the
// same Debian package) on Mesa's OSMesa, which renders with llvmpipe.
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <imgui.h>
#include <imgui_impl_opengl2.h>

#include <vector>

#include "demo_run.h"
#include "demo_script.h"

namespace imgui_client {
namespace {

// glReadPixels' rows run bottom to top; Image's top to bottom.
Image ReadFramebuffer() {
    std::vector<uint8_t> rgba(size_t(kDisplayWidth) * kDisplayHeight * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kDisplayWidth, kDisplayHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image;
    image.width = kDisplayWidth;
    image.height = kDisplayHeight;
    image.rgb.resize(size_t(kDisplayWidth) * kDisplayHeight * 3);
    for (int y = 0; y < kDisplayHeight; ++y) {
        const uint8_t* row = &rgba[size_t(kDisplayHeight - 1 - y) * kDisplayWidth * 4];
        for (int x = 0; x < kDisplayWidth; ++x)
            for (int c = 0; c < 3; ++c) image.rgb[(size_t(y) * kDisplayWidth + x) * 3 + c] = row[x * 4 + c];
    }
    return image;
}

}  // namespace

RunResult RunGl2OnMesa(const RunOptions& options) {
    RunResult result;
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!context) return result.error = "OSMesaCreateContextExt failed", result;
    std::vector<uint8_t> framebuffer(size_t(kDisplayWidth) * kDisplayHeight * 4);
    if (!OSMesaMakeCurrent(context, framebuffer.data(), GL_UNSIGNED_BYTE, kDisplayWidth, kDisplayHeight)) {
        OSMesaDestroyContext(context);
        return result.error = "OSMesaMakeCurrent failed", result;
    }
    result.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

    CreateDemoContext();
    ImGui_ImplOpenGL2_Init();
    double renderMs = 0, imguiMs = 0;
    size_t nextCapture = 0;
    for (int frame = 0; frame < kFrameCount; ++frame) {
        const double start = NowMs();
        ImGui_ImplOpenGL2_NewFrame();
        ImDrawData* drawData = BuildDemoFrame(frame);
        const double built = NowMs();
        glViewport(0, 0, kDisplayWidth, kDisplayHeight);
        glClearColor(kClearRed / 255.0f, kClearGreen / 255.0f, kClearBlue / 255.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL2_RenderDrawData(drawData);
        glFinish();  // what a swap waits for
        const double end = NowMs();
        if (nextCapture < options.captureFrames.size() && options.captureFrames[nextCapture] == frame) {
            result.captures.push_back(ReadFramebuffer());
            ++nextCapture;
        }
        if (frame > 0) {
            imguiMs += built - start;
            renderMs += end - built;
        }
    }
    result.renderMsPerFrame = renderMs / (kFrameCount - 1);
    result.imguiMsPerFrame = imguiMs / (kFrameCount - 1);
    result.scriptCheck = CheckScriptEffects();
    ImGui_ImplOpenGL2_Shutdown();
    DestroyDemoContext();
    OSMesaDestroyContext(context);
    return result;
}

}  // namespace imgui_client
