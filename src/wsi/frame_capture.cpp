#include "wsi/frame_capture.h"

#include "wsi/png_writer.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace soft9 {

void CaptureFrameIfEnabled(const FrameBuffer& frame) {
    // Read on every present, so a test (or a debugger) can switch capture on
    // and off while the program runs.
    const char* dir = std::getenv("SOFT9_CAPTURE_DIR");
    if (!dir || !*dir || frame.width == 0 || frame.height == 0) return;
    static std::atomic<unsigned long long> counter{0};
    const unsigned long long index = counter++;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06llu.png", index);
    try {
        std::string path(dir);
        if (path.back() != '/') path += '/';
        path += name;
        WritePngFile(path.c_str(), frame.width, frame.height, frame.pixels.data(), frame.width);
    } catch (const std::bad_alloc&) {
        // No capture then; see above.
    }
}

}  // namespace soft9
