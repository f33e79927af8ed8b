// Who soft9's adapter says it is: GetAdapterIdentifier, GetAdapterLUID,
// GetAdapterMonitor. Every value is fixed (or derived from the library
// version), so programs and tests see the same identity on every machine.
#pragma once

#include <d3d9.h>

namespace soft9 {

// PCI-style IDs. 0x50F9 ("soft9") is not an ID of a GPU vendor, so no
// application's vendor-specific workaround (NVIDIA 0x10DE, AMD 0x1002, Intel
// 0x8086, Microsoft's WARP 0x1414) is triggered by soft9.
constexpr DWORD kAdapterVendorId = 0x50F9;
constexpr DWORD kAdapterDeviceId = 0x0009;
constexpr DWORD kAdapterSubSysId = 0;
constexpr DWORD kAdapterRevision = 0;

// D3DENUM_NO_DRIVERVERSION (9Ex): not every SDK header defines it.
constexpr DWORD kEnumNoDriverVersion = 0x00000004;

// Fills *identifier for the one adapter. `flags` must already be validated
// (0, D3DENUM_WHQL_LEVEL, D3DENUM_NO_DRIVERVERSION).
//   Driver "soft9.so", Description "soft9 software rasterizer",
//   DeviceName "\\.\DISPLAY1" (the name Windows gives the first display);
//   DriverVersion: HIWORD(HighPart) major, LOWORD(HighPart) minor,
//   HIWORD(LowPart) patch, LOWORD(LowPart) 0 (Windows' product.version.
//   subversion.build order), or 0 with D3DENUM_NO_DRIVERVERSION;
//   DeviceIdentifier: a GUID derived from the description and the version
//   (Windows changes it when the driver/chip pair changes);
//   WHQLLevel: 0 (soft9 is not WHQL-certified) for IDirect3D9; 1 for
//   IDirect3D9Ex, which on Windows Vista and later reports 1 without checking.
void FillAdapterIdentifier(bool isEx, DWORD flags, D3DADAPTER_IDENTIFIER9* identifier);

// The adapter's LUID (9Ex): fixed, as there is one adapter per process.
LUID AdapterLuid();

// The adapter's monitor handle: a fixed, non-NULL value that is never
// dereferenced.
HMONITOR AdapterMonitor();

}  // namespace soft9
