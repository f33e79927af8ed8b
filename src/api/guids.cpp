// Defines every IID that d3d9.h declares, as dxguid.lib does on Windows, so
// programs that use IID_IDirect3DTexture9 and friends link without INITGUID.
#pragma GCC visibility push(default)
#define INITGUID
#include <d3d9.h>
#pragma GCC visibility pop
