#include "wsi/headless_window.h"

#include <mutex>
#include <new>
#include <unordered_map>

namespace soft9 {
namespace {

// The registry of live headless windows, keyed by the handle handed out.
struct Registry {
    std::mutex mutex;
    std::unordered_map<const void*, std::shared_ptr<HeadlessWindow>> windows;
};

Registry& TheRegistry() {
    // Leaked on purpose: windows may be destroyed from static destructors of
    // the application after this translation unit's statics are gone.
    static Registry* registry = new Registry;
    return *registry;
}

}  // namespace

HeadlessWindow::HeadlessWindow(UINT width, UINT height) : width_(width), height_(height) {
    std::lock_guard<std::mutex> lock(frame_.mutex);
    frame_.Reset(width, height);
}

HWND CreateHeadlessWindow(UINT width, UINT height) {
    if (width == 0 || height == 0) return nullptr;
    try {
        auto window = std::make_shared<HeadlessWindow>(width, height);
        Registry& registry = TheRegistry();
        std::lock_guard<std::mutex> lock(registry.mutex);
        const void* key = window.get();
        registry.windows.emplace(key, std::move(window));
        return reinterpret_cast<HWND>(const_cast<void*>(key));
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

void DestroyHeadlessWindow(HWND handle) {
    if (!handle) return;
    std::shared_ptr<HeadlessWindow> doomed;  // destroyed outside the lock
    Registry& registry = TheRegistry();
    std::lock_guard<std::mutex> lock(registry.mutex);
    auto it = registry.windows.find(handle);
    if (it == registry.windows.end()) return;
    doomed = std::move(it->second);
    registry.windows.erase(it);
}

std::shared_ptr<HeadlessWindow> FindHeadlessWindow(HWND handle) {
    if (!handle) return nullptr;
    Registry& registry = TheRegistry();
    std::lock_guard<std::mutex> lock(registry.mutex);
    auto it = registry.windows.find(handle);
    return it == registry.windows.end() ? nullptr : it->second;
}

}  // namespace soft9
