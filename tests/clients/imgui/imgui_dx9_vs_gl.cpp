// clients.imgui_dx9_vs_gl: Dear ImGui's demo window, driven headless by a
// fixed input script, rendered by Debian's imgui_impl_dx9.cpp on soft9 and by
// its imgui_impl_opengl2.cpp on Mesa's llvmpipe (OSMesa). The last frames
// must match (kMinMatchingFraction of the pixels within kChannelTolerance, no
// differing region larger than kMaxRegionSize), and a run whose device is
// lost and recovered through the backend's Invalidate/Reset/Create path
// must render the frames after the reset bit for bit as a run without loss.
// Prints the frame times of both renderers (not asserted).
// Usage: imgui_dx9_vs_gl <output directory> [--write-images]
#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "demo_run.h"
#include "demo_script.h"
#include "image_compare.h"

using namespace imgui_client;

namespace {

constexpr int kLastFrame = kFrameCount - 1;
// The lost-device run loses its device after this frame's Present; the
// backend example resets it two Presents later (the first TestCooperativeLevel
// answers D3DERR_DEVICELOST, the next D3DERR_DEVICENOTRESET).
constexpr int kLoseAfterFrame = kFrameCount - 12;
constexpr int kFirstFrameAfterReset = kLoseAfterFrame + 3;

int failures = 0;

void Fail(const std::string& what) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
}

bool RunSucceeded(const char* name, const RunResult& run, size_t captures) {
    for (const std::string& note : run.notes) std::printf("%s: %s\n", name, note.c_str());
    if (!run.error.empty()) return Fail(std::string(name) + ": " + run.error), false;
    if (run.captures.size() != captures) return Fail(std::string(name) + ": frames missing"), false;
    if (!run.scriptCheck.empty()) Fail(std::string(name) + ": the input script " + run.scriptCheck);
    return true;
}

void WriteImage(const Image& image, const std::string& directory, const char* name) {
    const std::string path = directory + "/" + name;
    if (WritePng(image, path))
        std::printf("wrote %s\n", path.c_str());
    else
        std::printf("could not write %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s <output directory> [--write-images]\n", argv[0]);
        return 2;
    }
    const std::string outputDirectory = argv[1];
    const bool writeImages = argc > 2 && std::strcmp(argv[2], "--write-images") == 0;
    mkdir(outputDirectory.c_str(), 0755);

    RunOptions plain;
    plain.captureFrames = {kFirstFrameAfterReset, kLastFrame};
    RunOptions lost = plain;
    lost.loseDeviceAfterFrame = kLoseAfterFrame;

    const RunResult gl = RunInChildProcess([&] { return RunGl2OnMesa(plain); });
    const RunResult dx9 = RunInChildProcess([&] { return RunDx9OnSoft9(plain); });
    const RunResult dx9Lost = RunInChildProcess([&] { return RunDx9OnSoft9(lost); });
    const bool glOk = RunSucceeded("OpenGL2 backend", gl, 2);
    const bool dx9Ok = RunSucceeded("DX9 backend", dx9, 2);
    const bool lostOk = RunSucceeded("DX9 backend, device lost", dx9Lost, 2);

    std::printf("%d frames of ShowDemoWindow() at %dx%d\n", kFrameCount, kDisplayWidth, kDisplayHeight);
    if (dx9Ok)
        std::printf("DX9 backend on %s: %.2f ms/frame rendering (ImGui itself %.2f ms/frame)\n", dx9.renderer.c_str(),
                    dx9.renderMsPerFrame, dx9.imguiMsPerFrame);
    if (glOk)
        std::printf("OpenGL2 backend on %s: %.2f ms/frame rendering (ImGui itself %.2f ms/frame)\n",
                    gl.renderer.c_str(), gl.renderMsPerFrame, gl.imguiMsPerFrame);

    if (glOk && dx9Ok) {
        const Image& actual = dx9.captures[1];
        const Image& reference = gl.captures[1];
        const Comparison c = CompareImages(actual, reference);
        std::printf("frame %d, soft9 vs llvmpipe: %.4f%% of pixels within %d/255 (%ld differ, largest difference %d), "
                    "largest differing region %dx%d at (%d, %d)\n",
                    kLastFrame, c.matchingFraction * 100.0, kChannelTolerance, c.differing, c.maxChannelDifference,
                    c.largestRegionWidth, c.largestRegionHeight, c.largestRegionX, c.largestRegionY);
        if (!c.passes()) {
            Fail("the DX9 backend's image on soft9 does not match the OpenGL2 backend's on llvmpipe");
        }
        if (!c.passes() || writeImages) {
            WriteImage(actual, outputDirectory, "imgui_dx9_soft9.png");
            WriteImage(reference, outputDirectory, "imgui_gl2_llvmpipe.png");
            WriteImage(DifferenceImage(actual, reference), outputDirectory, "imgui_difference.png");
        }
    }

    if (dx9Ok && lostOk) {
        if (dx9Lost.resetFrame < 0 || dx9Lost.resetFrame >= kFirstFrameAfterReset) {
            Fail("the lost device was not reset before frame " + std::to_string(kFirstFrameAfterReset));
        }
        const int frames[2] = {kFirstFrameAfterReset, kLastFrame};
        for (int i = 0; i < 2; ++i) {
            const bool same = dx9Lost.captures[i].rgb == dx9.captures[i].rgb;
            std::printf("frame %d after the device loss and reset: %s\n", frames[i],
                        same ? "identical to the run without loss" : "DIFFERENT");
            if (!same) {
                Fail("frame " + std::to_string(frames[i]) + " after the reset differs from the run without loss");
                const std::string name = "imgui_dx9_after_reset_frame" + std::to_string(frames[i]) + ".png";
                WriteImage(dx9Lost.captures[i], outputDirectory, name.c_str());
            }
        }
    }
    std::printf("%s\n", failures == 0 ? "PASS" : "FAILED");
    return failures == 0 ? 0 : 1;
}
