#include "api/adapter_identity.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#ifndef SOFT9_LIBRARY_VERSION_MAJOR
#define SOFT9_LIBRARY_VERSION_MAJOR 0
#define SOFT9_LIBRARY_VERSION_MINOR 0
#define SOFT9_LIBRARY_VERSION_PATCH 0
#endif

namespace soft9 {
namespace {

constexpr char kDriver[] = "soft9.so";
constexpr char kDescription[] = "soft9 software rasterizer";
constexpr char kDeviceName[] = "\\\\.\\DISPLAY1";

void CopyString(char* dst, size_t capacity, const char* src) {
    std::snprintf(dst, capacity, "%s", src);
}

// FNV-1a, 64 bits: a stable hash with no dependency; the GUID only has to be
// the same for the same identity and differ between versions.
uint64_t Fnv1a(const char* text, uint64_t hash) {
    for (; *text; ++text) {
        hash ^= uint8_t(*text);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

GUID DeviceIdentifierGuid() {
    char name[128];
    std::snprintf(name, sizeof name, "%s|%d.%d.%d", kDescription, SOFT9_LIBRARY_VERSION_MAJOR,
                  SOFT9_LIBRARY_VERSION_MINOR, SOFT9_LIBRARY_VERSION_PATCH);
    const uint64_t high = Fnv1a(name, 0xcbf29ce484222325ull);
    const uint64_t low = Fnv1a(name, high ^ 0x9e3779b97f4a7c15ull);
    GUID guid;
    guid.Data1 = DWORD(high >> 32);
    guid.Data2 = WORD(high >> 16);
    // RFC 9562 version 8 (custom) and variant 10xx, so the GUID is well formed.
    guid.Data3 = WORD((high & 0x0fff) | 0x8000);
    for (int i = 0; i < 8; ++i) guid.Data4[i] = BYTE(low >> (56 - 8 * i));
    guid.Data4[0] = BYTE((guid.Data4[0] & 0x3f) | 0x80);
    return guid;
}

}  // namespace

void FillAdapterIdentifier(bool isEx, DWORD flags, D3DADAPTER_IDENTIFIER9* identifier) {
    std::memset(identifier, 0, sizeof *identifier);
    CopyString(identifier->Driver, sizeof identifier->Driver, kDriver);
    CopyString(identifier->Description, sizeof identifier->Description, kDescription);
    CopyString(identifier->DeviceName, sizeof identifier->DeviceName, kDeviceName);
    if (!(flags & kEnumNoDriverVersion)) {
        identifier->DriverVersion.HighPart =
            LONG((DWORD(SOFT9_LIBRARY_VERSION_MAJOR) << 16) | DWORD(SOFT9_LIBRARY_VERSION_MINOR));
        identifier->DriverVersion.LowPart = DWORD(SOFT9_LIBRARY_VERSION_PATCH) << 16;
    }
    identifier->VendorId = kAdapterVendorId;
    identifier->DeviceId = kAdapterDeviceId;
    identifier->SubSysId = kAdapterSubSysId;
    identifier->Revision = kAdapterRevision;
    identifier->DeviceIdentifier = DeviceIdentifierGuid();
    identifier->WHQLLevel = isEx ? 1 : 0;
}

LUID AdapterLuid() {
    LUID luid;
    luid.LowPart = 0x0000D3D9;
    luid.HighPart = 0;
    return luid;
}

HMONITOR AdapterMonitor() { return reinterpret_cast<HMONITOR>(static_cast<uintptr_t>(0x50F79)); }

}  // namespace soft9
