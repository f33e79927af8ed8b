// Headless windows (soft9/soft9.h) and the registry behind them.
#include "wsi/headless_window.h"
#include "wsi/window.h"

#include <d3d9.h>
#include <soft9/soft9.h>

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace {

TEST(HeadlessWindowTest, HasItsClientSize) {
    HWND window = Soft9CreateHeadlessWindow(640, 480);
    ASSERT_NE(window, nullptr);
    UINT width = 0, height = 0;
    ASSERT_TRUE(soft9::GetWindowClientSize(window, &width, &height));
    EXPECT_EQ(width, 640u);
    EXPECT_EQ(height, 480u);
    Soft9DestroyHeadlessWindow(window);
    EXPECT_FALSE(soft9::GetWindowClientSize(window, &width, &height));
}

TEST(HeadlessWindowTest, ZeroSizeIsRefused) {
    EXPECT_EQ(Soft9CreateHeadlessWindow(0, 10), nullptr);
    EXPECT_EQ(Soft9CreateHeadlessWindow(10, 0), nullptr);
}

TEST(HeadlessWindowTest, UnknownHandlesAreNeverDereferenced) {
    UINT width = 0, height = 0;
    EXPECT_FALSE(soft9::GetWindowClientSize(nullptr, &width, &height));
    int notAWindow = 0;
    EXPECT_FALSE(soft9::GetWindowClientSize(reinterpret_cast<HWND>(&notAWindow), &width, &height));
    EXPECT_FALSE(soft9::GetWindowClientSize(reinterpret_cast<HWND>(0x10), &width, &height));
    // Destroying them is ignored.
    Soft9DestroyHeadlessWindow(nullptr);
    Soft9DestroyHeadlessWindow(reinterpret_cast<HWND>(&notAWindow));
    HWND window = Soft9CreateHeadlessWindow(4, 4);
    Soft9DestroyHeadlessWindow(window);
    Soft9DestroyHeadlessWindow(window);  // twice: the second is an unknown handle
}

TEST(HeadlessWindowTest, WindowsAreDistinctAndStartBlack) {
    HWND a = Soft9CreateHeadlessWindow(3, 2);
    HWND b = Soft9CreateHeadlessWindow(5, 7);
    ASSERT_NE(a, b);
    std::shared_ptr<soft9::HeadlessWindow> window = soft9::FindHeadlessWindow(b);
    ASSERT_TRUE(window);
    EXPECT_EQ(window->Width(), 5u);
    {
        std::lock_guard<std::mutex> lock(window->Frame().mutex);
        EXPECT_EQ(window->Frame().width, 5u);
        EXPECT_EQ(window->Frame().height, 7u);
        for (uint32_t pixel : window->Frame().pixels) EXPECT_EQ(pixel, 0xff000000u);
    }
    Soft9DestroyHeadlessWindow(a);
    Soft9DestroyHeadlessWindow(b);
    // The shared pointer keeps the memory valid after destruction.
    EXPECT_EQ(window->Height(), 7u);
    EXPECT_FALSE(soft9::FindHeadlessWindow(b));
}

TEST(HeadlessWindowTest, RegistryIsThreadSafe) {
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([] {
            for (int i = 0; i < 200; ++i) {
                HWND window = Soft9CreateHeadlessWindow(1 + i % 7, 1 + i % 5);
                UINT w = 0, h = 0;
                EXPECT_TRUE(soft9::GetWindowClientSize(window, &w, &h));
                EXPECT_EQ(w, UINT(1 + i % 7));
                Soft9DestroyHeadlessWindow(window);
            }
        });
    }
    for (std::thread& thread : threads) thread.join();
}

}  // namespace
