# SDL windows (docs/sdl-windows.md) on a real X display: the test program
# runs under Xvfb (xvfb-run), opens SDL2 windows, presents to them through the
# shared libsoft9 and reads the pixels back from the X server (libX11's
# XGetImage of the root window: a screenshot of the display).
find_package(SDL2 CONFIG REQUIRED)
find_package(X11 REQUIRED)
find_program(SOFT9_XVFB_RUN xvfb-run REQUIRED)

add_executable(soft9_sdl_window_tests sdl_window_test.cpp x11_screenshot.cpp)
target_compile_options(soft9_sdl_window_tests PRIVATE ${SOFT9_WARNINGS})
target_link_libraries(soft9_sdl_window_tests PRIVATE soft9 SDL2::SDL2 X11::X11 GTest::gtest GTest::gtest_main)
# A 24-bit display (xvfb-run's default screen has 8 bits per pixel); -a picks
# a free display number. xvfb-run -a is racy (two runs started at once can
# pick the same number and one fails to connect), and ctest runs tests in
# parallel, so every Xvfb test holds the RESOURCE_LOCK xvfb_display.
# -noreset: Xvfb otherwise resets when its last client disconnects, and a
# test that quits SDL's video and starts it again (sdl.display_modes) can
# connect during that reset and get "x11 not available" (seen under
# scripts/lsan.sh on a loaded machine).
add_test(NAME sdl.window_present
  COMMAND ${SOFT9_XVFB_RUN} -a -s "-screen 0 640x480x24 -nolisten tcp -noreset" $<TARGET_FILE:soft9_sdl_window_tests>)
set_tests_properties(sdl.window_present PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb_display ENVIRONMENT "SDL_VIDEODRIVER=x11")

# GetAdapterDisplayMode / EnumAdapterModes report the real display while SDL
# video is initialized: Xvfb's screen, whose size the -screen argument sets
# (and SOFT9_TEST_SCREEN tells the test).
add_executable(soft9_sdl_display_mode_tests sdl_display_modes_test.cpp)
target_compile_options(soft9_sdl_display_mode_tests PRIVATE ${SOFT9_WARNINGS})
target_link_libraries(soft9_sdl_display_mode_tests PRIVATE soft9 SDL2::SDL2 GTest::gtest GTest::gtest_main)
add_test(NAME sdl.display_modes
  COMMAND ${SOFT9_XVFB_RUN} -a -s "-screen 0 800x600x24 -nolisten tcp -noreset" $<TARGET_FILE:soft9_sdl_display_mode_tests>)
set_tests_properties(sdl.display_modes PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb_display ENVIRONMENT "SDL_VIDEODRIVER=x11;SOFT9_TEST_SCREEN=800x600")

# A sample run with --window (samples/common/sample_window.cpp) shows its
# frame in an SDL window: `clear` on a screen of its size (its window is
# centred, so at 0, 0), its background and colour bars read back from the
# display after it exited 0.
if(SOFT9_BUILD_SAMPLES)
  add_executable(soft9_sample_window_check sample_window_check.cpp)
  target_compile_options(soft9_sample_window_check PRIVATE ${SOFT9_WARNINGS})
  target_link_libraries(soft9_sample_window_check PRIVATE X11::X11)
  add_test(NAME sdl.sample_window
    COMMAND ${SOFT9_XVFB_RUN} -a -s "-screen 0 640x480x24 -nolisten tcp -noreset"
            $<TARGET_FILE:soft9_sample_window_check> $<TARGET_FILE:sample_clear> 3
            2,2=203060 40,100=ffffff 120,100=ffff00 200,100=00ffff 444,100=ff0000 4,100=203060 80,288=f0a020)
  set_tests_properties(sdl.sample_window PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb_display ENVIRONMENT "SDL_VIDEODRIVER=x11")
endif()
