# Sample programs: plain D3D9 code (they also build for Windows with mingw).
# `scripts/main.sh` runs each one headless and writes out/<name>.png.
add_library(soft9_sample_window STATIC common/sample_window.cpp)
target_include_directories(soft9_sample_window PUBLIC common)
target_link_libraries(soft9_sample_window PUBLIC soft9)

add_executable(sample_clear clear/clear.cpp)
target_link_libraries(sample_clear PRIVATE soft9_sample_window)
target_compile_options(sample_clear PRIVATE ${SOFT9_WARNINGS})

foreach(sample vertices lighting)
  add_executable(sample_${sample} ${sample}/${sample}.cpp)
  target_link_libraries(sample_${sample} PRIVATE soft9_sample_window)
  target_compile_options(sample_${sample} PRIVATE ${SOFT9_WARNINGS})
endforeach()

# "shaders" assembles its shaders with D3DXAssembleShader (libsoft9x).
add_executable(sample_shaders shaders/shaders.cpp)
target_link_libraries(sample_shaders PRIVATE soft9_sample_window soft9x)
target_compile_options(sample_shaders PRIVATE ${SOFT9_WARNINGS})

# "matrices" and "textures" build their transforms with the D3DX math library.
foreach(sample matrices textures)
  add_executable(sample_${sample} ${sample}/${sample}.cpp)
  target_link_libraries(sample_${sample} PRIVATE soft9_sample_window soft9x)
  target_compile_options(sample_${sample} PRIVATE ${SOFT9_WARNINGS})
endforeach()

# The seed's examples and the larger scene: "pixel_shaders" (the guide's
# PixelShader1-4 listings), "recipes" (multi-stream and blend recipes) and
# "scene" (multi-texture, lights, fog, alpha blending; fixed function and a
# vs_2_0 / ps_2_0 path). They assemble shaders or use D3DX shapes (libsoft9x).
foreach(sample pixel_shaders recipes scene)
  file(GLOB sample_sources ${sample}/*.cpp)
  add_executable(sample_${sample} ${sample_sources})
  target_link_libraries(sample_${sample} PRIVATE soft9_sample_window soft9x)
  target_compile_options(sample_${sample} PRIVATE ${SOFT9_WARNINGS})
endforeach()

# --window (common/sample_window.cpp): the samples show their frames in an
# SDL2 window, passing the SDL_Window* as the HWND (docs/sdl-windows.md).
find_package(SDL2 CONFIG REQUIRED)
target_link_libraries(soft9_sample_window PUBLIC SDL2::SDL2)

# "meshes" (tutorial 6) draws a D3DXCreateTeapot mesh (libsoft9x).
add_executable(sample_meshes meshes/meshes.cpp)
target_link_libraries(sample_meshes PRIVATE soft9_sample_window soft9x)
target_compile_options(sample_meshes PRIVATE ${SOFT9_WARNINGS})

# "imgui_demo": Dear ImGui's demo window through its DX9 renderer backend
# and, with --window, its SDL2 platform backend (both compiled from Debian's
# libimgui-dev, cmake/imgui.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/imgui.cmake)
if(SOFT9_IMGUI_FOUND)
  add_executable(sample_imgui_demo imgui_demo/imgui_demo.cpp ${SOFT9_IMGUI_BACKEND_SOURCE_DIR}/imgui_impl_sdl.cpp)
  target_link_libraries(sample_imgui_demo PRIVATE soft9_sample_window soft9_imgui_dx9 soft9_imgui)
  target_compile_options(sample_imgui_demo PRIVATE ${SOFT9_WARNINGS})
endif()
