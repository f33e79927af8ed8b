// Marks the functions libsoft9 exports. The library builds with
// -fvisibility=hidden, so everything without this stays internal.
#pragma once

#define SOFT9_EXPORT extern "C" __attribute__((visibility("default")))
